// Tokenizer rules of studiomdl-behaviour.md §3 plus the leniencies (/* */, braces, includes).
#include "core/error.h"
#include "importers/qc/qc_tokenizer.h"

#include <gtest/gtest.h>

namespace {

std::vector<std::string> texts(const std::string& qc) {
  std::vector<std::string> out;
  for (const auto& token : gb::lex_qc(qc, "t.qc", nullptr)) out.push_back(token.text);
  return out;
}

using Strings = std::vector<std::string>;

TEST(QcTokenizer, QuotedTokenKeepsBackslashBeforeClosingQuote) {
  EXPECT_EQ(texts("$cd \".\\\"\n$cdtexture \".\\\""), (Strings{"$cd", ".\\", "$cdtexture", ".\\"}));
}

TEST(QcTokenizer, QuotedTokenMaySpanLinesAndHoldSpaces) {
  auto tokens = gb::lex_qc("a \"x y\nz\" b\nc", "t.qc", nullptr);
  ASSERT_EQ(tokens.size(), 4u);
  EXPECT_EQ(tokens[1].text, "x y\nz");
  EXPECT_TRUE(tokens[1].quoted);
  EXPECT_FALSE(tokens[2].first_on_line); // b follows the closing quote on line 2
  EXPECT_EQ(tokens[2].line, 2);
  EXPECT_TRUE(tokens[3].first_on_line);
}

TEST(QcTokenizer, LineCommentsOfEachKind) {
  EXPECT_EQ(texts("a // b c\nd ; e\nf # g\nh;i\nj"), (Strings{"a", "d", "f", "h", "j"}));
  // Only at the start of a token: inside a word they are ordinary characters.
  EXPECT_EQ(texts("headcrabbed#1 a/b"), (Strings{"headcrabbed#1", "a/b"}));
}

TEST(QcTokenizer, BlockCommentsSpanLines) {
  EXPECT_EQ(texts("/*\n$body x y\n*/ $cd a /* c */ b"), (Strings{"$cd", "a", "b"}));
}

TEST(QcTokenizer, UnterminatedBlockCommentWarns) {
  std::vector<std::string> warnings;
  auto tokens = gb::lex_qc("a\n/* open\n$cd x", "t.qc", &warnings);
  EXPECT_EQ(tokens.size(), 1u);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("t.qc:2"), std::string::npos);
}

TEST(QcTokenizer, BracesSplitFromWordsButNotFromQuotes) {
  EXPECT_EQ(texts("{event 7 40}"), (Strings{"{", "event", "7", "40", "}"}));
  EXPECT_EQ(texts("{ \"{mask.bmp\" }"), (Strings{"{", "{mask.bmp", "}"}));
}

TEST(QcTokenizer, PositionsAndFirstOnLine) {
  auto tokens = gb::lex_qc("$a b\n  c", "t.qc", nullptr);
  ASSERT_EQ(tokens.size(), 3u);
  EXPECT_EQ(tokens[1].column, 4);
  EXPECT_FALSE(tokens[1].first_on_line);
  EXPECT_EQ(tokens[2].line, 2);
  EXPECT_EQ(tokens[2].column, 3);
  EXPECT_TRUE(tokens[2].first_on_line);
}

TEST(QcTokenizer, UnterminatedQuoteIsAnErrorWithPosition) {
  try {
    gb::lex_qc("a\n  \"open", "t.qc", nullptr);
    FAIL();
  } catch (const gb::Error& e) {
    EXPECT_EQ(e.where().line, 2);
    EXPECT_EQ(e.where().column, 3);
  }
}

TEST(QcTokenizer, IncludesAreNestedAndRelativeToTheQcFolder) {
  gb::MemoryFileSource files;
  files.add("m/x.qc", "$a 1\n$include \"inc/one.qci\"\n$b 2");
  files.add("m/inc/one.qci", "$c 3\n$include \"inc/TWO.qci\"");
  files.add("m/inc/two.qci", "$d 4");
  gb::QcTokenizer in(files, "m/x.qc", "m", nullptr);
  std::vector<std::string> got;
  while (auto token = in.next()) got.push_back(token->text);
  EXPECT_EQ(got, (Strings{"$a", "1", "$c", "3", "$d", "4", "$b", "2"}));
}

TEST(QcTokenizer, SameLineReadsStopAtTheLineEnd) {
  gb::MemoryFileSource files;
  files.add("x.qc", "$scale\n1");
  gb::QcTokenizer in(files, "x.qc", ".", nullptr);
  in.next();
  EXPECT_FALSE(in.next_on_line());
  try {
    in.expect_on_line("a scale");
    FAIL();
  } catch (const gb::Error& e) {
    EXPECT_EQ(e.where().file, "x.qc");
    EXPECT_EQ(e.where().line, 1);
    EXPECT_NE(std::string(e.what()).find("incomplete"), std::string::npos);
  }
}

TEST(QcTokenizer, IncludeCycleIsAnErrorNamingTheIncludeLine) {
  gb::MemoryFileSource files;
  files.add("x.qc", "$a\n$include \"self.qci\"");
  files.add("self.qci", "$b\n\n$include \"self.qci\"");
  gb::QcTokenizer in(files, "x.qc", ".", nullptr);
  try {
    while (in.next()) {
    }
    FAIL();
  } catch (const gb::Error& e) {
    EXPECT_EQ(e.where().file, "self.qci");
    EXPECT_EQ(e.where().line, 3);
    EXPECT_NE(std::string(e.what()).find("cycle"), std::string::npos);
  }
}

TEST(QcTokenizer, MissingIncludeNamesFileAndLine) {
  gb::MemoryFileSource files;
  files.add("x.qc", "$a\n\n$include \"gone.qci\"");
  gb::QcTokenizer in(files, "x.qc", ".", nullptr);
  try {
    while (in.next()) {
    }
    FAIL();
  } catch (const gb::Error& e) {
    EXPECT_EQ(e.where().file, "x.qc");
    EXPECT_EQ(e.where().line, 3);
    EXPECT_NE(std::string(e.what()).find("gone.qci"), std::string::npos);
  }
}

TEST(QcTokenizer, IncludeWithoutFileNameIsIncomplete) {
  gb::MemoryFileSource files;
  files.add("x.qc", "$include\n\"a.qci\"");
  files.add("a.qci", "$a");
  gb::QcTokenizer in(files, "x.qc", ".", nullptr);
  EXPECT_THROW(in.next(), gb::Error);
}

} // namespace

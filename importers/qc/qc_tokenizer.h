// QC tokenizer (studiomdl-behaviour.md §3) with the leniencies real sources need: `/* */`
// comments, braces split off unquoted tokens, and `$include` resolved wherever a token is read.
#pragma once

#include "core/file_source.h"

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace gb {

struct QcToken {
  std::string text;           // without quotes
  std::string file;           // the QC or include it came from
  int line = 0;               // 1-based, line where the token starts
  int column = 0;             // 1-based byte column
  bool first_on_line = false; // no token precedes it on its line
  bool quoted = false;
};

// Splits one file's text into tokens; comments are dropped here. Exposed for tests.
// `warnings` receives "file:line: ..." notes (an unterminated /* comment).
std::vector<QcToken> lex_qc(const std::string& text, const std::string& file_name,
                            std::vector<std::string>* warnings);

class QcTokenizer {
public:
  // `include_base`: folder $include paths are relative to (the QC's folder, the original
  // build scripts' working directory); the including file's folder is tried second.
  QcTokenizer(const FileSource& files, const std::filesystem::path& qc_path,
              std::filesystem::path include_base, std::vector<std::string>* warnings);
  ~QcTokenizer();

  // The next token, crossing lines; empty at the end of the main file.
  std::optional<QcToken> next();
  // The next token only if it is on the same line as the last one returned.
  std::optional<QcToken> next_on_line();
  // Same-line token that must exist: else "file:line: line is incomplete, expected <what>".
  QcToken expect_on_line(const std::string& what);
  // Next token crossing lines that must exist: else "file:line: unexpected end of file".
  QcToken expect(const std::string& what);
  // Look at the next token (crossing lines) without taking it.
  const QcToken* peek();
  // Drops the rest of the current line.
  void skip_line();
  // Position of the last token returned (for messages).
  const QcToken& last() const { return last_; }

  static constexpr int kMaxIncludeDepth = 16;
  // Totals over the whole QC: includes that each include many others multiply (20 x 20 x ...
  // six levels deep ran for minutes). Real sources include a handful of files.
  static constexpr int kMaxIncludedFiles = 1000;
  static constexpr size_t kMaxTotalText = size_t(64) << 20; // bytes of QC text, includes too

private:
  struct Frame;
  const QcToken* peek_raw();
  void push_file(const std::filesystem::path& path, const std::string& display);
  void open_include(const QcToken& command);
  std::string include_chain(const std::string& next) const;

  const FileSource& files_;
  std::filesystem::path include_base_;
  std::vector<std::string>* warnings_;
  std::vector<std::unique_ptr<Frame>> stack_;
  QcToken last_;
  bool any_returned_ = false;
  int included_files_ = 0;
  size_t total_text_ = 0;
  QcToken last_include_; // the file name of the $include being opened
};

} // namespace gb

// The include stack over lexed files: `$include file` is expanded wherever a token is read.
#include "importers/qc/qc_tokenizer.h"

#include "core/error.h"
#include "core/strings.h"

namespace gb {

namespace fs = std::filesystem;

struct QcTokenizer::Frame {
  fs::path path; // as found, used for the cycle check
  std::string display;
  std::vector<QcToken> tokens;
  size_t next = 0;
};

QcTokenizer::QcTokenizer(const FileSource& files, const fs::path& qc_path, fs::path include_base,
                         std::vector<std::string>* warnings)
    : files_(files), include_base_(std::move(include_base)), warnings_(warnings) {
  push_file(qc_path, qc_path.string());
}

QcTokenizer::~QcTokenizer() = default;

void QcTokenizer::push_file(const fs::path& path, const std::string& display) {
  auto frame = std::make_unique<Frame>();
  frame->path = path.lexically_normal();
  frame->display = display;
  std::string text = files_.read(path);
  total_text_ += text.size();
  if (total_text_ > kMaxTotalText && !stack_.empty())
    fail_at_line(last_include_.file, last_include_.line, last_include_.column,
                 "more than " + std::to_string(kMaxTotalText >> 20) +
                     " MiB of QC text in all, with includes (" + include_chain(display) + ")");
  if (const std::string problem = text_encoding_problem(text); !problem.empty())
    fail_in_file(display, problem);
  if (text.starts_with("\xEF\xBB\xBF")) text.erase(0, 3); // a UTF-8 byte order mark
  frame->tokens = lex_qc(text, display, warnings_);
  // The first token of an included file starts a line of its own.
  if (!frame->tokens.empty()) frame->tokens.front().first_on_line = true;
  stack_.push_back(std::move(frame));
}

void QcTokenizer::open_include(const QcToken& command) {
  Frame& current = *stack_.back();
  if (current.next >= current.tokens.size() || current.tokens[current.next].first_on_line)
    fail_at_line(command.file, command.line, command.column,
                 "line is incomplete: $include needs a file name");
  QcToken name = current.tokens[current.next++];
  // Anything else on the $include line is not part of the command.
  while (current.next < current.tokens.size() && !current.tokens[current.next].first_on_line)
    ++current.next;
  auto found = files_.find(include_base_, name.text);
  if (!found) found = files_.find(current.path.parent_path(), name.text);
  if (!found)
    fail_at_line(name.file, name.line, name.column,
                 "cannot find include '" + name.text + "' (tried " +
                     (include_base_ / name.text).lexically_normal().string() + ")");
  fs::path normal = found->lexically_normal();
  for (const auto& frame : stack_)
    if (frame->path == normal)
      fail_at_line(name.file, name.line, name.column,
                   "include cycle: '" + name.text + "' is already being read");
  if (int(stack_.size()) > kMaxIncludeDepth)
    fail_at_line(name.file, name.line, name.column,
                 "includes nested deeper than " + std::to_string(kMaxIncludeDepth) + " levels");
  if (++included_files_ > kMaxIncludedFiles)
    fail_at_line(name.file, name.line, name.column,
                 "more than " + std::to_string(kMaxIncludedFiles) + " included files in all (" +
                     include_chain(found->string()) + ")");
  last_include_ = name;
  push_file(*found, found->string());
}

// "include chain: main.qc > a.qci > b.qci", from the main file to `next`.
std::string QcTokenizer::include_chain(const std::string& next) const {
  std::string chain = "include chain: ";
  for (const auto& frame : stack_) chain += frame->display + " > ";
  return chain + next;
}

const QcToken* QcTokenizer::peek_raw() {
  while (!stack_.empty()) {
    Frame& frame = *stack_.back();
    if (frame.next >= frame.tokens.size()) {
      if (stack_.size() == 1) return nullptr;
      stack_.pop_back();
      continue;
    }
    const QcToken& token = frame.tokens[frame.next];
    if (equals_ignore_case(token.text, "$include")) {
      QcToken command = token;
      ++frame.next;
      open_include(command);
      continue;
    }
    return &token;
  }
  return nullptr;
}

const QcToken* QcTokenizer::peek() {
  return peek_raw();
}

std::optional<QcToken> QcTokenizer::next() {
  const QcToken* token = peek_raw();
  if (!token) return std::nullopt;
  last_ = *token;
  ++stack_.back()->next;
  any_returned_ = true;
  return last_;
}

std::optional<QcToken> QcTokenizer::next_on_line() {
  if (!any_returned_) return std::nullopt;
  // Includes only start at a command, never in the middle of a line: look without expanding.
  Frame& frame = *stack_.back();
  if (frame.next >= frame.tokens.size()) return std::nullopt;
  const QcToken& token = frame.tokens[frame.next];
  if (token.first_on_line) return std::nullopt;
  last_ = token;
  ++frame.next;
  return last_;
}

QcToken QcTokenizer::expect_on_line(const std::string& what) {
  auto token = next_on_line();
  if (!token)
    fail_at_line(last_.file, last_.line, last_.column, "line is incomplete: expected " + what);
  return *token;
}

QcToken QcTokenizer::expect(const std::string& what) {
  auto token = next();
  if (!token)
    fail_at_line(last_.file, last_.line, last_.column, "unexpected end of file: expected " + what);
  return *token;
}

void QcTokenizer::skip_line() {
  while (next_on_line()) {
  }
}

} // namespace gb

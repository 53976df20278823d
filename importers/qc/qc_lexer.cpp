// One QC file's text into tokens. Why not a streaming reader: QC files are small and a token
// list makes "is there another token on this line?" a simple flag test.
#include "importers/qc/qc_tokenizer.h"

#include "core/error.h"

namespace gb {

namespace {

struct Cursor {
  const std::string& text;
  size_t pos = 0;
  int line = 1;
  size_t line_start = 0;
  bool at_end() const { return pos >= text.size(); }
  unsigned char peek(size_t ahead = 0) const {
    return pos + ahead < text.size() ? static_cast<unsigned char>(text[pos + ahead]) : 0;
  }
  int column() const { return int(pos - line_start) + 1; }
  // A line ends at LF, at CRLF, or at a CR alone (old Mac editors).
  bool at_line_end() const { return peek() == '\n' || (peek() == '\r' && peek(1) != '\n'); }
  void advance() {
    if (at_line_end()) {
      ++line;
      line_start = pos + 1;
    }
    ++pos;
  }
};

bool is_space(unsigned char c) {
  return c <= 32;
}
bool is_brace(unsigned char c) {
  return c == '{' || c == '}';
}

void skip_to_line_end(Cursor& c) {
  while (!c.at_end() && c.peek() != '\n' && c.peek() != '\r') c.advance();
}

// Skips a /* */ comment; an unterminated one runs to the end of the file (with a warning),
// as Valve's compiler would simply have skipped those lines.
void skip_block_comment(Cursor& c, const std::string& file, std::vector<std::string>* warnings) {
  int line = c.line;
  c.advance();
  c.advance();
  while (!c.at_end() && !(c.peek() == '*' && c.peek(1) == '/')) c.advance();
  if (c.at_end()) {
    if (warnings)
      warnings->push_back(file + ":" + std::to_string(line) + ": unterminated /* comment");
    return;
  }
  c.advance();
  c.advance();
}

bool starts_comment(const Cursor& c) {
  unsigned char ch = c.peek();
  return ch == ';' || ch == '#' || (ch == '/' && c.peek(1) == '/');
}

std::string read_quoted(Cursor& c, const std::string& file) {
  int line = c.line, column = c.column();
  c.advance();
  size_t start = c.pos;
  while (!c.at_end() && c.peek() != '"') c.advance();
  if (c.at_end()) fail_at_line(file, line, column, "unterminated quoted string");
  std::string text = c.text.substr(start, c.pos - start);
  c.advance();
  return text;
}

std::string read_bare(Cursor& c) {
  if (is_brace(c.peek())) {
    std::string brace(1, char(c.peek()));
    c.advance();
    return brace;
  }
  size_t start = c.pos;
  while (!c.at_end() && !is_space(c.peek()) && c.peek() != ';' && !is_brace(c.peek())) c.advance();
  return c.text.substr(start, c.pos - start);
}

} // namespace

std::vector<QcToken> lex_qc(const std::string& text, const std::string& file_name,
                            std::vector<std::string>* warnings) {
  std::vector<QcToken> tokens;
  Cursor c{text};
  int last_token_line = 0;
  while (true) {
    while (!c.at_end() && is_space(c.peek())) c.advance();
    if (c.at_end()) break;
    if (starts_comment(c)) {
      skip_to_line_end(c);
      continue;
    }
    if (c.peek() == '/' && c.peek(1) == '*') {
      skip_block_comment(c, file_name, warnings);
      continue;
    }
    QcToken token;
    token.file = file_name;
    token.line = c.line;
    token.column = c.column();
    token.first_on_line = c.line != last_token_line;
    token.quoted = c.peek() == '"';
    token.text = token.quoted ? read_quoted(c, file_name) : read_bare(c);
    last_token_line = c.line; // a quoted token may end on a later line
    tokens.push_back(std::move(token));
  }
  return tokens;
}

} // namespace gb

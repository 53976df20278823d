#include "core/error.h"

#include "core/strings.h"

namespace gb {

std::string format_position(const SourcePosition& where) {
  std::string text = where.file;
  if (where.line > 0) {
    text += ":" + std::to_string(where.line);
    if (where.column > 0) text += ":" + std::to_string(where.column);
  } else if (where.byte_offset >= 0) {
    text += ": byte " + std::to_string(where.byte_offset);
  }
  return text;
}

Error::Error(SourcePosition where, const std::string& what)
    : std::runtime_error(escape_control_characters(format_position(where) + ": " + what)),
      where_(std::move(where)), detail_(what) {}

void fail_at_line(const std::string& file, int line, int column, const std::string& what) {
  throw Error(SourcePosition{file, line, column, -1}, what);
}

void fail_at_byte(const std::string& file, int64_t offset, const std::string& what) {
  throw Error(SourcePosition{file, 0, 0, offset}, what);
}

void fail_in_file(const std::string& file, const std::string& what) {
  throw Error(SourcePosition{file, 0, 0, -1}, what);
}

} // namespace gb

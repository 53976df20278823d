// Errors that carry where in which file they happened, so that every message can read
// "file:line:column: what was expected" (text) or "file: byte N: what" (binary).
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>

namespace gb {

struct SourcePosition {
  std::string file;
  int line = 0;             // 1-based, 0 = unknown (binary files)
  int column = 0;           // 1-based, 0 = unknown
  int64_t byte_offset = -1; // for binary files, -1 = unknown
};

// "file:line:column" / "file:line" / "file: byte N" / "file".
std::string format_position(const SourcePosition& where);

class Error : public std::runtime_error {
public:
  Error(SourcePosition where, const std::string& what);
  const SourcePosition& where() const { return where_; }
  const std::string& detail() const { return detail_; }

private:
  SourcePosition where_;
  std::string detail_;
};

// Shorthands for the two kinds of position.
[[noreturn]] void fail_at_line(const std::string& file, int line, int column,
                               const std::string& what);
[[noreturn]] void fail_at_byte(const std::string& file, int64_t offset, const std::string& what);
[[noreturn]] void fail_in_file(const std::string& file, const std::string& what);

} // namespace gb

// Small string helpers used across formats.
#pragma once

#include <string>
#include <string_view>

namespace gb {

std::string to_lower_ascii(std::string_view text);
bool equals_ignore_case(std::string_view a, std::string_view b);
bool starts_with_ignore_case(std::string_view text, std::string_view prefix);
bool contains_ignore_case(std::string_view text, std::string_view needle);

// `text` with every control character (below 0x20, and 0x7F) written as an escape (`\n`, `\t`,
// `\r`, `\e`, `\xHH`): a file or bone name holding a newline or a terminal escape sequence
// then cannot fake or hide lines of output. Backslashes stay as they are (Windows paths in
// QCs read as written); escape_bytes is the exact, unambiguous form. Used wherever a message
// is formed (gb::Error) or printed (warnings, batch progress).
std::string escape_control_characters(std::string_view text);

// True when `text` is well-formed UTF-8 (no overlong forms, surrogates or stray bytes).
bool is_valid_utf8(std::string_view text);
// `text` with each byte that is not part of a well-formed UTF-8 sequence replaced by U+FFFD.
std::string replace_invalid_utf8(std::string_view text);
// Every byte that is not printable ASCII as `\xHH` (backslashes doubled): the exact bytes of a
// name, readable in any encoding.
std::string escape_bytes(std::string_view text);

// `text` without a leading UTF-8 byte order mark (editors of the studiomdl era write one).
std::string_view without_utf8_bom(std::string_view text);

// Empty when `bytes` can be text in an 8-bit encoding (ASCII, UTF-8, Latin-1); else why not,
// "byte N: ..." naming where: UTF-16 (by its byte order mark, or by NUL bytes at every other
// position) or binary data (a NUL byte, which no text file holds).
std::string text_encoding_problem(std::string_view bytes);

} // namespace gb

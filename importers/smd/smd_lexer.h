// Line and field scanning for SMD text. Header-only so that the hot loops (a bone pose or a
// vertex line per call) inline: parsing numbers is where a model compile spends its time, so
// there are no iostreams and no allocations per line, only string_view slicing and from_chars.
#pragma once

#include "core/error.h"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>

namespace gb::smd {

inline bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f';
}

// Clinger's fast path for the numbers SMDs are made of ("-12.345678"): at most 9 digits, no
// exponent, a mantissa up to 2^24. Mantissa and power of ten are then exact floats and one
// IEEE division rounds correctly, so the result is bit-identical to std::from_chars (the tests
// check it), at a fraction of the cost. Returns false, consuming nothing, for anything else.
inline bool parse_plain_decimal(const char*& p, const char* end, float& value) {
  static constexpr float kPowersOfTen[10] = {1e0f, 1e1f, 1e2f, 1e3f, 1e4f,
                                             1e5f, 1e6f, 1e7f, 1e8f, 1e9f};
  const char* s = p;
  const bool negative = s < end && *s == '-';
  if (negative) ++s;
  uint32_t mantissa = 0;
  int digits = 0, decimals = 0;
  for (; s < end && unsigned(*s - '0') < 10; ++s, ++digits)
    mantissa = mantissa * 10 + unsigned(*s - '0');
  if (s < end && *s == '.')
    for (++s; s < end && unsigned(*s - '0') < 10; ++s, ++digits, ++decimals)
      mantissa = mantissa * 10 + unsigned(*s - '0');
  if (digits == 0 || digits > 9 || mantissa > (1u << 24) || (s < end && !is_space(*s)))
    return false;
  const float magnitude = float(mantissa) / kPowersOfTen[decimals];
  value = negative ? -magnitude : magnitude;
  p = s;
  return true;
}

// A field as a message shows it: its first 40 bytes, then "...". A damaged file can hold a
// line of a gigabyte, which a message must not copy (escaped, four times over).
inline std::string shown(std::string_view field) {
  constexpr size_t kShownBytes = 40;
  if (field.size() <= kShownBytes) return std::string(field);
  return std::string(field.substr(0, kShownBytes)) + "...";
}

// One line of the file, without its line end ('\n', CR LF or a lone CR) and trailing blanks.
struct Line {
  std::string_view text;
  int number = 0; // 1-based
};

// Walks the file line by line, skipping blank lines and `//` comment lines (blank lines are
// tolerated anywhere, unlike studiomdl, which misreads them).
class LineCursor {
public:
  explicit LineCursor(std::string_view text)
      : next_(text.data()), end_(text.data() + text.size()), newline_(find_newline(next_)) {}

  bool next(Line& line) {
    while (next_ < end_) {
      const char* begin = next_;
      const char* stop = line_end(begin);
      next_ = stop < end_ ? stop + 1 : end_;
      ++number_;
      last_length_ = int(stop - begin);
      while (stop > begin && is_space(stop[-1])) --stop;
      const char* first = begin;
      while (first < stop && is_space(*first)) ++first;
      if (first == stop) continue;
      if (stop - first >= 2 && first[0] == '/' && first[1] == '/') continue;
      line.text = std::string_view(begin, size_t(stop - begin));
      line.number = number_;
      return true;
    }
    return false;
  }

  // Where the end of the file is, for "expected ... before the end of the file".
  int end_line() const { return ends_with_newline() ? number_ + 1 : number_; }
  int end_column() const { return ends_with_newline() ? 1 : last_length_ + 1; }

private:
  bool ends_with_newline() const { return number_ == 0 || end_[-1] == '\n' || end_[-1] == '\r'; }

  const char* find_newline(const char* from) const {
    if (from == end_) return end_;
    const void* found = std::memchr(from, '\n', size_t(end_ - from));
    return found ? static_cast<const char*>(found) : end_;
  }

  // Where the line from `begin` ends: at its '\n', or at a CR not followed by one (old Mac
  // editors end lines with CR alone, as QC files allow too). The next '\n' is remembered, so
  // a file of CR-only lines is not searched to its end once per line.
  const char* line_end(const char* begin) {
    if (newline_ < begin) newline_ = find_newline(begin);
    const char* cr = static_cast<const char*>(std::memchr(begin, '\r', size_t(newline_ - begin)));
    return cr && cr + 1 < newline_ ? cr : newline_;
  }

  const char* next_;
  const char* end_;
  const char* newline_; // the next '\n' at or after next_, or end_
  int number_ = 0;
  int last_length_ = 0;
};

// Reads the whitespace-separated fields of one line, left to right. Every read names what it
// expected, so a failure reads "file:line:column: expected <what>, found '<field>'".
class Fields {
public:
  Fields(const Line& line, const std::string& file)
      : line_(line), file_(file), p_(line.text.data()), end_(line.text.data() + line.text.size()) {}

  bool at_end() {
    skip_spaces();
    return p_ == end_;
  }
  int column() const { return int(p_ - line_.text.data()) + 1; }
  int line_number() const { return line_.number; }

  // The next field without consuming it; empty at the end of the line.
  std::string_view peek() {
    skip_spaces();
    const char* stop = p_;
    while (stop < end_ && !is_space(*stop)) ++stop;
    return std::string_view(p_, size_t(stop - p_));
  }

  std::string_view word(const char* what) {
    std::string_view field = peek();
    if (field.empty()) fail_expected(what);
    p_ += field.size();
    return field;
  }

  int integer(const char* what) {
    skip_spaces();
    int value = 0;
    const char* start = p_ < end_ && *p_ == '+' ? p_ + 1 : p_;
    auto [stop, ec] = std::from_chars(start, end_, value);
    if (ec != std::errc() || stop == start || (stop < end_ && !is_space(*stop)))
      fail_expected(what);
    p_ = stop;
    return value;
  }

  float number(const char* what) {
    skip_spaces();
    float value = 0.0f;
    if (parse_plain_decimal(p_, end_, value)) return value;
    const char* start = p_ < end_ && *p_ == '+' ? p_ + 1 : p_;
    auto [stop, ec] = std::from_chars(start, end_, value);
    if (ec != std::errc() || stop == start || (stop < end_ && !is_space(*stop)))
      fail_expected(what);
    // from_chars accepts "nan" and "inf"; neither is a position, angle or texture coordinate.
    if (!std::isfinite(value))
      fail(column(), std::string("expected ") + what + ", found '" + shown(peek()) +
                         "' (not a finite number)");
    p_ = stop;
    return value;
  }

  // A name in double quotes (may hold spaces; no escapes, as in studiomdl) or a bare word.
  std::string_view name(const char* what) {
    skip_spaces();
    if (p_ == end_ || *p_ != '"') return word(what);
    const char* open = p_;
    const char* close =
        static_cast<const char*>(std::memchr(open + 1, '"', size_t(end_ - open - 1)));
    if (!close) fail(column(), std::string("expected the closing '\"' of ") + what);
    p_ = close + 1;
    return std::string_view(open + 1, size_t(close - open - 1));
  }

  // Everything left on the line, trimmed.
  std::string_view rest() {
    skip_spaces();
    std::string_view text(p_, size_t(end_ - p_));
    p_ = end_;
    return text;
  }

  void expect_end(const char* after) {
    if (!at_end()) fail(column(), std::string("unexpected '") + shown(peek()) + "' after " + after);
  }

  [[noreturn]] void fail_expected(const char* what) {
    std::string_view field = peek();
    std::string found = field.empty() ? "the end of the line" : "'" + shown(field) + "'";
    fail(column(), std::string("expected ") + what + ", found " + found);
  }
  [[noreturn]] void fail(int column, const std::string& what) const {
    fail_at_line(file_, line_.number, column, what);
  }

private:
  void skip_spaces() {
    while (p_ < end_ && is_space(*p_)) ++p_;
  }

  const Line& line_;
  const std::string& file_;
  const char* p_;
  const char* end_;
};

// Case-insensitive keyword test for the first field of a line (the SDK guide itself writes
// "Skeleton" and "Time"; studiomdl only accepts lower case, accepting both costs nothing).
inline bool is_keyword(std::string_view field, std::string_view keyword) {
  if (field.size() != keyword.size()) return false;
  for (size_t i = 0; i < field.size(); ++i) {
    char c = field[i];
    if (c >= 'A' && c <= 'Z') c = char(c - 'A' + 'a');
    if (c != keyword[i]) return false;
  }
  return true;
}

} // namespace gb::smd

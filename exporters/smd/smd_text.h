// An output buffer that prints SMD fields: integers, floats (shortest round-trip or 6
// decimals), names. std::to_chars only: no locale, no iostreams, no printf per number.
#pragma once

#include <charconv>
#include <string>
#include <string_view>

namespace gb::smd {

class SmdText {
public:
  explicit SmdText(bool lossless) : lossless_(lossless) {}

  void word(std::string_view text) { out_ += text; }
  void line(std::string_view text) {
    out_ += text;
    out_ += '\n';
  }
  void end_line() { out_ += '\n'; }
  void quoted(std::string_view text) {
    out_ += '"';
    out_ += text;
    out_ += '"';
  }
  // Each number is preceded by one space, except at the start of a line.
  void integer(int value) {
    separate();
    char buffer[16];
    out_.append(buffer, size_t(std::to_chars(buffer, buffer + sizeof buffer, value).ptr - buffer));
  }
  void number(float value) {
    separate();
    char buffer[64];
    // Shortest form that parses back to the same float (what %.9g guarantees, fewer digits);
    // otherwise studiomdl's customary 6 decimals.
    std::to_chars_result result = lossless_ ? std::to_chars(buffer, buffer + sizeof buffer, value)
                                            : std::to_chars(buffer, buffer + sizeof buffer, value,
                                                            std::chars_format::fixed, 6);
    if (result.ec != std::errc()) // a huge value in fixed notation: fall back to shortest
      result = std::to_chars(buffer, buffer + sizeof buffer, value);
    out_.append(buffer, size_t(result.ptr - buffer));
  }

  std::string take() { return std::move(out_); }
  void reserve(size_t bytes) { out_.reserve(bytes); }

private:
  void separate() {
    if (!out_.empty() && out_.back() != '\n') out_ += ' ';
  }

  bool lossless_;
  std::string out_;
};

} // namespace gb::smd

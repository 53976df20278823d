#include "core/strings.h"

#include <algorithm>
#include <cstdint>
#include <cstdio>

namespace gb {

static char lower(char c) {
  return (c >= 'A' && c <= 'Z') ? char(c - 'A' + 'a') : c;
}

std::string to_lower_ascii(std::string_view text) {
  std::string out(text);
  for (char& c : out) c = lower(c);
  return out;
}

bool equals_ignore_case(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i)
    if (lower(a[i]) != lower(b[i])) return false;
  return true;
}

bool starts_with_ignore_case(std::string_view text, std::string_view prefix) {
  return text.size() >= prefix.size() && equals_ignore_case(text.substr(0, prefix.size()), prefix);
}

bool contains_ignore_case(std::string_view text, std::string_view needle) {
  return to_lower_ascii(text).find(to_lower_ascii(needle)) != std::string::npos;
}

std::string escape_control_characters(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    if (byte >= 0x20 && byte != 0x7F) {
      out += c;
    } else if (c == '\n') {
      out += "\\n";
    } else if (c == '\r') {
      out += "\\r";
    } else if (c == '\t') {
      out += "\\t";
    } else if (byte == 0x1B) {
      out += "\\e";
    } else {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02X", unsigned(byte));
      out += hex;
    }
  }
  return out;
}

namespace {

// Length of the well-formed UTF-8 sequence at text[i], 0 when there is none.
size_t utf8_sequence_length(std::string_view text, size_t i) {
  const auto at = [&](size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char lead = at(i);
  if (lead < 0x80) return 1;
  size_t length = 0;
  uint32_t code = 0;
  if (lead >= 0xC2 && lead <= 0xDF) {
    length = 2;
    code = lead & 0x1F;
  } else if (lead >= 0xE0 && lead <= 0xEF) {
    length = 3;
    code = lead & 0x0F;
  } else if (lead >= 0xF0 && lead <= 0xF4) {
    length = 4;
    code = lead & 0x07;
  } else {
    return 0;
  }
  if (text.size() - i < length) return 0;
  for (size_t k = 1; k < length; ++k) {
    if ((at(i + k) & 0xC0) != 0x80) return 0;
    code = code << 6 | (at(i + k) & 0x3F);
  }
  const bool overlong = (length == 3 && code < 0x800) || (length == 4 && code < 0x10000);
  const bool surrogate = code >= 0xD800 && code <= 0xDFFF;
  return overlong || surrogate || code > 0x10FFFF ? 0 : length;
}

} // namespace

bool is_valid_utf8(std::string_view text) {
  for (size_t i = 0; i < text.size();) {
    const size_t length = utf8_sequence_length(text, i);
    if (length == 0) return false;
    i += length;
  }
  return true;
}

std::string replace_invalid_utf8(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (size_t i = 0; i < text.size();) {
    const size_t length = utf8_sequence_length(text, i);
    if (length == 0) {
      out += "\xEF\xBF\xBD";
      ++i;
    } else {
      out.append(text.substr(i, length));
      i += length;
    }
  }
  return out;
}

std::string escape_bytes(std::string_view text) {
  std::string out;
  for (const char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    if (c == '\\') {
      out += "\\\\";
    } else if (byte >= 0x20 && byte < 0x7F) {
      out += c;
    } else {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02X", unsigned(byte));
      out += hex;
    }
  }
  return out;
}

std::string_view without_utf8_bom(std::string_view text) {
  if (text.starts_with("\xEF\xBB\xBF")) text.remove_prefix(3);
  return text;
}

std::string text_encoding_problem(std::string_view bytes) {
  if (bytes.starts_with("\xFF\xFE") || bytes.starts_with("\xFE\xFF"))
    return "byte 0: UTF-16 text (byte order mark " +
           std::string(bytes[0] == '\xFF' ? "FF FE" : "FE FF") + "); save it as UTF-8 or ASCII";
  // UTF-16 without a byte order mark: ASCII characters with a NUL beside each one.
  const size_t sample = std::min<size_t>(bytes.size(), 512) & ~size_t(1);
  size_t nul_even = 0, nul_odd = 0;
  for (size_t i = 0; i < sample; ++i)
    if (bytes[i] == '\0') ++(i % 2 ? nul_odd : nul_even);
  if (sample >= 4 && (nul_even * 2 >= sample / 2 || nul_odd * 2 >= sample / 2) &&
      (nul_even == 0 || nul_odd == 0))
    return "byte " + std::to_string(nul_odd ? 1 : 0) +
           ": UTF-16 text (a NUL byte beside every character); save it as UTF-8 or ASCII";
  // A NUL is binary, as git and grep decide; other control bytes read as blanks (studiomdl).
  const size_t nul = bytes.find('\0');
  if (nul != std::string_view::npos)
    return "byte " + std::to_string(nul) + ": binary data, not text (a 0x00 byte)";
  return {};
}

} // namespace gb

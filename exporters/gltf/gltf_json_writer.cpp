#include "exporters/gltf/gltf_json_writer.h"

#include <charconv>
#include <cmath>

namespace gb::gltf {
namespace {

// Length of the valid UTF-8 sequence starting at text[i] (a byte >= 0x80), 0 if invalid:
// no overlong forms, no surrogates, nothing above U+10FFFF.
size_t utf8_length(std::string_view text, size_t i) {
  const auto byte = [&](size_t k) { return uint8_t(i + k < text.size() ? text[i + k] : 0); };
  const auto tail = [&](size_t k) { return (byte(k) & 0xC0) == 0x80; };
  const uint8_t b0 = byte(0), b1 = byte(1);
  if (b0 >= 0xC2 && b0 <= 0xDF) return tail(1) ? 2 : 0;
  if (b0 >= 0xE0 && b0 <= 0xEF) {
    const bool ok = (b0 == 0xE0 ? b1 >= 0xA0 : true) && (b0 == 0xED ? b1 <= 0x9F : true);
    return ok && tail(1) && tail(2) ? 3 : 0;
  }
  if (b0 >= 0xF0 && b0 <= 0xF4) {
    const bool ok = (b0 == 0xF0 ? b1 >= 0x90 : true) && (b0 == 0xF4 ? b1 <= 0x8F : true);
    return ok && tail(1) && tail(2) && tail(3) ? 4 : 0;
  }
  return 0;
}

void put_escape(std::string& out, unsigned char c) {
  switch (c) {
  case '"':
    out += "\\\"";
    return;
  case '\\':
    out += "\\\\";
    return;
  case '\b':
    out += "\\b";
    return;
  case '\f':
    out += "\\f";
    return;
  case '\n':
    out += "\\n";
    return;
  case '\r':
    out += "\\r";
    return;
  case '\t':
    out += "\\t";
    return;
  default:
    break;
  }
  static const char kHex[] = "0123456789abcdef";
  const char text[6] = {'\\', 'u', '0', '0', kHex[c >> 4], kHex[c & 15]};
  out.append(text, sizeof text);
}

} // namespace

void put_int(std::string& out, int64_t value) {
  char text[24];
  out.append(text, std::to_chars(text, text + sizeof text, value).ptr);
}

void put_double(std::string& out, double value) {
  if (!std::isfinite(value)) {
    out += "null";
    return;
  }
  char text[32];
  char* end = std::to_chars(text, text + sizeof text, value).ptr;
  out.append(text, end);
  if (std::string_view(text, size_t(end - text)).find_first_of(".e") == std::string_view::npos)
    out += ".0";
}

void put_string(std::string& out, std::string_view text) {
  out += '"';
  size_t plain = 0; // start of the run of bytes copied as they are
  for (size_t i = 0; i < text.size();) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c >= 0x20 && c != '"' && c != '\\' && c < 0x80) {
      ++i;
      continue;
    }
    const size_t length = c >= 0x80 ? utf8_length(text, i) : 0;
    if (length > 0) {
      i += length;
      continue;
    }
    out.append(text.data() + plain, i - plain);
    if (c >= 0x80)
      out += "\xEF\xBF\xBD"; // U+FFFD REPLACEMENT CHARACTER
    else
      put_escape(out, c);
    plain = ++i;
  }
  out.append(text.data() + plain, text.size() - plain);
  out += '"';
}

void JsonWriter::key(std::string_view name) {
  separate();
  out_ += '"';
  out_ += name;
  out_ += "\":";
  comma_ = false;
}

} // namespace gb::gltf

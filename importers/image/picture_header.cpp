// PNG: 8-byte signature, then the IHDR chunk (u32 length 13, "IHDR", u32 width, u32 height,
// all big-endian). JPEG: FF D8, then segments FF <marker> <u16 length> ...; a start-of-frame
// marker (C0-CF except C4 DHT, C8 JPG and CC DAC) holds precision (1 byte), height and width.
#include "importers/image/picture_header.h"

#include <cstring>

namespace gb {
namespace {

uint32_t big_endian(std::span<const uint8_t> bytes, size_t at, int size) {
  uint32_t value = 0;
  for (int i = 0; i < size; ++i) value = value << 8 | bytes[at + size_t(i)];
  return value;
}

std::optional<PictureHeader> png_header(std::span<const uint8_t> bytes) {
  static const uint8_t signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (bytes.size() < 8 || std::memcmp(bytes.data(), signature, 8) != 0) return std::nullopt;
  PictureHeader header;
  header.format = "PNG";
  header.size_offset = 16;
  if (bytes.size() < 24 || std::memcmp(bytes.data() + 12, "IHDR", 4) != 0) return header; // 0x0
  header.width = big_endian(bytes, 16, 4);
  header.height = big_endian(bytes, 20, 4);
  return header;
}

bool is_start_of_frame(uint8_t marker) {
  return marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 && marker != 0xCC;
}

std::optional<PictureHeader> jpeg_header(std::span<const uint8_t> bytes) {
  if (bytes.size() < 4 || bytes[0] != 0xFF || bytes[1] != 0xD8) return std::nullopt;
  size_t at = 2;
  while (at + 4 <= bytes.size() && bytes[at] == 0xFF) {
    const uint8_t marker = bytes[at + 1];
    if (marker == 0xFF) { // fill byte
      ++at;
      continue;
    }
    const size_t length = big_endian(bytes, at + 2, 2);
    if (is_start_of_frame(marker)) {
      if (at + 9 > bytes.size()) return std::nullopt;
      PictureHeader header;
      header.format = "JPEG";
      header.height = big_endian(bytes, at + 5, 2);
      header.width = big_endian(bytes, at + 7, 2);
      header.size_offset = at + 5;
      return header;
    }
    if (marker == 0xD9 || marker == 0xDA) break; // end of image, start of scan: no SOF first
    at += 2 + length;
  }
  return std::nullopt;
}

} // namespace

std::optional<PictureHeader> read_picture_header(std::span<const uint8_t> bytes) {
  if (auto png = png_header(bytes)) return png;
  return jpeg_header(bytes);
}

std::string picture_size_problem(std::span<const uint8_t> bytes) {
  const std::optional<PictureHeader> header = read_picture_header(bytes);
  if (!header) return {};
  const std::string where =
      "byte " + std::to_string(header->size_offset) + " of the " + header->format + ": ";
  const std::string size = std::to_string(header->width) + " x " + std::to_string(header->height);
  if (header->width == 0 || header->height == 0) return where + "the image is " + size;
  if (header->width > uint32_t(kMaxSourceImageSide) ||
      header->height > uint32_t(kMaxSourceImageSide))
    return where + "the image is " + size + ", more than " + std::to_string(kMaxSourceImageSide) +
           " pixels on a side (a damaged header, not a texture)";
  return {};
}

} // namespace gb

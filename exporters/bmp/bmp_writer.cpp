// BMP encoding for 8-bit indexed images. Header choices follow the Half-Life texture BMPs of
// the corpus, so that a read/write round trip of such a file is byte-identical:
//  - biClrUsed = 256 and always the full 256-entry palette (Image::palette_colors is only
//    informative: entries past it are black anyway, and studiomdl copies all 256);
//  - biSizeImage = 0 (valid for uncompressed BMPs), resolution 0, biClrImportant = 0;
//  - positive height (bottom-up rows), each row padded with zeros to a multiple of 4 bytes.
#include "exporters/bmp/bmp_writer.h"

#include "core/error.h"

#include <cstdint>

namespace gb {

namespace {

constexpr uint32_t kHeadersSize = 14 + 40;
constexpr uint32_t kPaletteSize = 256 * 4;

void put_u16(std::string& out, uint32_t value) {
  out.push_back(char(value & 0xff));
  out.push_back(char((value >> 8) & 0xff));
}

void put_u32(std::string& out, uint32_t value) {
  put_u16(out, value & 0xffff);
  put_u16(out, value >> 16);
}

void check_image(const Image& image) {
  if (image.format != PixelFormat::Indexed8)
    fail_in_file(image.name, "only 8-bit indexed images can be written as Half-Life BMPs");
  if (image.width <= 0 || image.height <= 0)
    fail_in_file(image.name, "image size " + std::to_string(image.width) + "x" +
                                 std::to_string(image.height) + " is not positive");
  uint64_t expected = uint64_t(image.width) * uint64_t(image.height);
  if (image.pixels.size() != expected)
    fail_in_file(image.name, "image has " + std::to_string(image.pixels.size()) +
                                 " pixels, its size says " + std::to_string(expected));
  // The file size must fit the 32-bit bfSize field.
  uint64_t stride = (uint64_t(image.width) + 3) / 4 * 4;
  if (stride * uint64_t(image.height) > 0xffffffffull - kHeadersSize - kPaletteSize)
    fail_in_file(image.name, "image too large for a BMP file");
}

void put_headers(std::string& out, const Image& image, uint32_t pixel_bytes) {
  out += "BM";
  put_u32(out, kHeadersSize + kPaletteSize + pixel_bytes); // bfSize
  put_u32(out, 0);                                         // bfReserved1, bfReserved2
  put_u32(out, kHeadersSize + kPaletteSize);               // bfOffBits
  put_u32(out, 40);                                        // biSize
  put_u32(out, uint32_t(image.width));
  put_u32(out, uint32_t(image.height)); // positive: bottom-up
  put_u16(out, 1);                      // biPlanes
  put_u16(out, 8);                      // biBitCount
  put_u32(out, 0);                      // biCompression = BI_RGB
  put_u32(out, 0);                      // biSizeImage (0 is allowed for BI_RGB)
  put_u32(out, 0);                      // biXPelsPerMeter
  put_u32(out, 0);                      // biYPelsPerMeter
  put_u32(out, 256);                    // biClrUsed
  put_u32(out, 0);                      // biClrImportant
}

void put_palette(std::string& out, const Image& image) {
  for (size_t i = 0; i < 256; ++i) {
    out.push_back(char(image.palette[i * 3 + 2]));
    out.push_back(char(image.palette[i * 3 + 1]));
    out.push_back(char(image.palette[i * 3 + 0]));
    out.push_back('\0');
  }
}

} // namespace

std::string write_bmp(const Image& image) {
  check_image(image);
  const size_t width = size_t(image.width);
  const size_t stride = (width + 3) / 4 * 4;
  const uint32_t pixel_bytes = uint32_t(stride * size_t(image.height));
  std::string out;
  out.reserve(kHeadersSize + kPaletteSize + pixel_bytes);
  put_headers(out, image, pixel_bytes);
  put_palette(out, image);
  for (size_t row = size_t(image.height); row-- > 0;) {
    const auto* first = image.pixels.data() + row * width;
    out.append(reinterpret_cast<const char*>(first), width);
    out.append(stride - width, '\0');
  }
  return out;
}

} // namespace gb

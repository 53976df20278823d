#include "exporters/gltf/gltf_png.h"

#include "core/error.h"

#include <png.h>

namespace gb::gltf {
namespace {

std::vector<uint8_t> to_rgba(const Image& image, bool masked) {
  const size_t texels = size_t(image.width) * size_t(image.height);
  const size_t bytes_per_texel = image.format == PixelFormat::Rgba8 ? 4 : 1;
  if (image.width <= 0 || image.height <= 0 || image.pixels.size() != texels * bytes_per_texel)
    fail_in_file(image.name, "image has " + std::to_string(image.pixels.size()) +
                                 " bytes of pixels for " + std::to_string(image.width) + "x" +
                                 std::to_string(image.height));
  if (image.format == PixelFormat::Rgba8) return image.pixels;
  std::vector<uint8_t> rgba(texels * 4);
  for (size_t i = 0; i < texels; ++i) {
    const uint8_t index = image.pixels[i];
    for (int c = 0; c < 3; ++c)
      rgba[i * 4 + size_t(c)] = image.palette[size_t(index) * 3 + size_t(c)];
    rgba[i * 4 + 3] = (masked && index == 255) ? 0 : 255;
  }
  return rgba;
}

void append_bytes(png_structp png, png_bytep data, png_size_t length) {
  auto* out = static_cast<std::vector<uint8_t>*>(png_get_io_ptr(png));
  out->insert(out->end(), data, data + length);
}

void flush_nothing(png_structp) {}

} // namespace

std::vector<uint8_t> encode_png(const Image& image, bool masked) {
  std::vector<uint8_t> rgba = to_rgba(image, masked);
  std::vector<uint8_t> out;
  std::vector<png_bytep> rows(size_t(image.height));
  for (size_t y = 0; y < rows.size(); ++y) rows[y] = rgba.data() + y * size_t(image.width) * 4;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!png || !info) {
    png_destroy_write_struct(&png, &info);
    fail_in_file(image.name, "cannot start the PNG encoder");
  }
  // libpng reports errors by longjmp; nothing with a destructor is created past this point.
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    fail_in_file(image.name, "PNG encoding failed");
  }
  png_set_write_fn(png, &out, append_bytes, flush_nothing);
  png_set_IHDR(png, info, png_uint_32(image.width), png_uint_32(image.height), 8,
               PNG_COLOR_TYPE_RGBA, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  // Fast settings: zlib level 6 with every row filter tried was 69% of a whole model
  // conversion (bench/convert); textures of 8-bit origin compress well enough with SUB at 3.
  png_set_compression_level(png, 3);
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_SUB);
  png_set_rows(png, info, rows.data());
  png_write_png(png, info, PNG_TRANSFORM_IDENTITY, nullptr);
  png_destroy_write_struct(&png, &info);
  return out;
}

} // namespace gb::gltf

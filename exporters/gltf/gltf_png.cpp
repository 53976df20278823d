#include "exporters/gltf/gltf_png.h"

#include "core/error.h"

#include <thread>

#include <png.h>
#include <zlib.h>

namespace gb::gltf {
namespace {

void check_size(const Image& image) {
  const size_t texels = size_t(image.width) * size_t(image.height);
  const size_t bytes_per_texel = image.format == PixelFormat::Rgba8 ? 4 : 1;
  if (image.width <= 0 || image.height <= 0 || image.pixels.size() != texels * bytes_per_texel)
    fail_in_file(image.name, "image has " + std::to_string(image.pixels.size()) +
                                 " bytes of pixels for " + std::to_string(image.width) + "x" +
                                 std::to_string(image.height));
}

void append_bytes(png_structp png, png_bytep data, png_size_t length) {
  auto* out = static_cast<std::vector<uint8_t>*>(png_get_io_ptr(png));
  out->insert(out->end(), data, data + length);
}

void flush_nothing(png_structp) {}

// Colour type, palette and transparency of `image` (the chunks before the pixels).
void describe(png_structp png, png_infop info, const Image& image, bool masked) {
  const bool indexed = image.format == PixelFormat::Indexed8;
  png_set_IHDR(png, info, png_uint_32(image.width), png_uint_32(image.height), 8,
               indexed ? PNG_COLOR_TYPE_PALETTE : PNG_COLOR_TYPE_RGBA, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  if (!indexed) return;
  png_color palette[256];
  for (int i = 0; i < 256; ++i)
    palette[i] = png_color{image.palette[size_t(i) * 3], image.palette[size_t(i) * 3 + 1],
                           image.palette[size_t(i) * 3 + 2]};
  png_set_PLTE(png, info, palette, 256);
  if (!masked) return;
  png_byte alpha[256];
  for (int i = 0; i < 256; ++i) alpha[i] = i == 255 ? 0 : 255;
  png_set_tRNS(png, info, alpha, 256, nullptr);
}

} // namespace

std::vector<uint8_t> encode_png(const Image& image, bool masked) {
  check_size(image);
  const size_t row_bytes = size_t(image.width) * (image.format == PixelFormat::Rgba8 ? 4 : 1);
  std::vector<uint8_t> out;
  // Room for the stored pixels (a filter byte per row, chunk and block headers, palette), so
  // the output is not copied as it grows.
  out.reserve(row_bytes * size_t(image.height) * 17 / 16 + size_t(image.height) + 4096);
  std::vector<png_bytep> rows(size_t(image.height));
  for (size_t y = 0; y < rows.size(); ++y)
    rows[y] = const_cast<png_bytep>(image.pixels.data() + y * row_bytes); // libpng only reads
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
  describe(png, info, image, masked);
  // Indexed texels are stored, not deflated: Half-Life skins are noisy 8-bit art that deflate
  // shrinks by a third at best, for more instructions than the whole rest of the export even
  // at zlib level 1 (bench/convert/README.md); stored indices are still smaller than the
  // deflated RGBA PNGs this writer made of them before. Palette indices gain nothing from row
  // filters (the PNG specification advises none). RGBA (from other formats) keeps zlib level 3
  // with the SUB filter.
  const bool indexed = image.format == PixelFormat::Indexed8;
  png_set_compression_level(png, indexed ? Z_NO_COMPRESSION : 3);
  png_set_filter(png, PNG_FILTER_TYPE_BASE, indexed ? PNG_FILTER_NONE : PNG_FILTER_SUB);
  png_set_rows(png, info, rows.data());
  png_write_png(png, info, PNG_TRANSFORM_IDENTITY, nullptr);
  png_destroy_write_struct(&png, &info);
  return out;
}

PngEncoding start_png_encoding(const std::vector<ImageFile>& images, bool may_use_a_thread) {
  std::vector<std::pair<const Image*, bool>> jobs;
  size_t bytes = 0;
  for (const ImageFile& file : images) {
    jobs.emplace_back(file.source, file.masked);
    bytes += file.source->pixels.size();
  }
  auto encode = [jobs = std::move(jobs)] {
    std::vector<std::vector<uint8_t>> pngs;
    for (const auto& [image, masked] : jobs) pngs.push_back(encode_png(*image, masked));
    return pngs;
  };
  // A thread costs more than encoding a few small textures.
  const bool worth_a_thread =
      may_use_a_thread && bytes >= 256 * 1024 && std::thread::hardware_concurrency() > 1;
  return std::async(worth_a_thread ? std::launch::async : std::launch::deferred, std::move(encode));
}

void finish_png_encoding(PngEncoding& encoding, std::vector<ImageFile>& images) {
  std::vector<std::vector<uint8_t>> pngs = encoding.get();
  for (size_t i = 0; i < images.size(); ++i) images[i].png = std::move(pngs[i]);
}

} // namespace gb::gltf

// BMP reader and writer on the real corpus textures. Expected values were read from the files
// with a separate Python script (struct.unpack of the headers, palette entry = BGRx at
// 54 + 4 * index, pixel (x, y from the top) at bfOffBits + (height - 1 - y) * stride + x).
#include "core/files.h"
#include "exporters/bmp/bmp_writer.h"
#include "importers/bmp/bmp_reader.h"
#include "tests/support/test_support.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace {

namespace fs = std::filesystem;

std::vector<fs::path> corpus_bmps(const fs::path& corpus) {
  std::vector<fs::path> out;
  for (const auto& entry : fs::recursive_directory_iterator(corpus)) {
    std::string ext = entry.path().extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return char(std::tolower(c)); });
    if (entry.is_regular_file() && ext == ".bmp") out.push_back(entry.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::array<int, 3> rgb(const gb::Image& image, int index) {
  return {image.palette[size_t(index) * 3], image.palette[size_t(index) * 3 + 1],
          image.palette[size_t(index) * 3 + 2]};
}

int pixel(const gb::Image& image, int x, int y) {
  return image.pixels[size_t(y) * size_t(image.width) + size_t(x)];
}

uint32_t u32(const std::string& bytes, size_t at) {
  return uint32_t(uint8_t(bytes[at])) | uint32_t(uint8_t(bytes[at + 1])) << 8 |
         uint32_t(uint8_t(bytes[at + 2])) << 16 | uint32_t(uint8_t(bytes[at + 3])) << 24;
}

// The header our writer produces, judged from the raw bytes: 40-byte info header,
// biClrUsed = 256, pixels right after the palette, bfSize = file size, reserved, biSizeImage,
// resolution and biClrImportant all zero, palette pad bytes zero, row padding zero.
bool has_standard_header(const std::string& b) {
  if (b.size() < 1078 || u32(b, 2) != b.size() || u32(b, 6) != 0 || u32(b, 10) != 1078 ||
      u32(b, 14) != 40 || u32(b, 34) != 0 || u32(b, 38) != 0 || u32(b, 42) != 0 ||
      u32(b, 46) != 256 || u32(b, 50) != 0)
    return false;
  for (size_t i = 0; i < 256; ++i)
    if (b[54 + i * 4 + 3] != 0) return false;
  size_t width = u32(b, 18), height = u32(b, 22), stride = (width + 3) / 4 * 4;
  for (size_t row = 0; row < height; ++row)
    for (size_t x = width; x < stride; ++x)
      if (b[1078 + row * stride + x] != 0) return false;
  return true;
}

TEST(BmpCorpus, EveryCorpusBmpLoads) {
  GB_REQUIRE_CORPUS(corpus);
  std::vector<fs::path> files = corpus_bmps(corpus);
  EXPECT_EQ(files.size(), 108u); // find ../shared/corpus -iname '*.bmp' | wc -l
  for (const fs::path& file : files) {
    SCOPED_TRACE(file.string());
    gb::Image image = gb::read_bmp(file);
    EXPECT_EQ(image.format, gb::PixelFormat::Indexed8);
    EXPECT_GT(image.width, 0);
    EXPECT_GT(image.height, 0);
    EXPECT_EQ(image.pixels.size(), size_t(image.width) * size_t(image.height));
    EXPECT_EQ(image.palette_colors, 256); // every corpus file declares 0 (= 256) or 256
    EXPECT_EQ(image.name, file.filename().string());
  }
}

TEST(BmpCorpus, CubeIs37x35WithPaddedRowsFlippedTopDown) {
  GB_REQUIRE_CORPUS(corpus);
  gb::Image image = gb::read_bmp(corpus / "hl-sources/cube/models/cube/cube.bmp");
  EXPECT_EQ(image.width, 37);
  EXPECT_EQ(image.height, 35);
  EXPECT_EQ(image.palette_colors, 256); // biClrUsed is 0
  EXPECT_EQ(pixel(image, 0, 0), 254);
  EXPECT_EQ(pixel(image, 36, 0), 254);
  EXPECT_EQ(pixel(image, 0, 34), 254);
  EXPECT_EQ(pixel(image, 36, 34), 0); // bottom-right differs from the other corners
  EXPECT_EQ(pixel(image, 35, 33), 113);
  EXPECT_EQ(pixel(image, 20, 5), 254);
  EXPECT_EQ(rgb(image, 0), (std::array<int, 3>{0, 0, 0}));
  EXPECT_EQ(rgb(image, 1), (std::array<int, 3>{128, 0, 0}));
  EXPECT_EQ(rgb(image, 100), (std::array<int, 3>{128, 128, 64}));
  EXPECT_EQ(rgb(image, 113), (std::array<int, 3>{32, 192, 64}));
  EXPECT_EQ(rgb(image, 254), (std::array<int, 3>{0, 255, 255}));
  EXPECT_EQ(rgb(image, 255), (std::array<int, 3>{255, 255, 255}));
}

TEST(BmpCorpus, StrooperEyeNonSquareUpperCaseExtension) {
  GB_REQUIRE_CORPUS(corpus);
  gb::Image image = gb::read_bmp(corpus / "hl-sources/strooper/textures/strooper/eye_01.BMP");
  EXPECT_EQ(image.width, 64);
  EXPECT_EQ(image.height, 62);
  EXPECT_EQ(image.palette_colors, 256);
  EXPECT_EQ(pixel(image, 0, 0), 29);
  EXPECT_EQ(pixel(image, 5, 3), 117);
  EXPECT_EQ(pixel(image, 63, 61), 200);
  EXPECT_EQ(pixel(image, 0, 61), 159);
  EXPECT_EQ(pixel(image, 32, 30), 236);
  EXPECT_EQ(rgb(image, 0), (std::array<int, 3>{38, 59, 48}));
  EXPECT_EQ(rgb(image, 29), (std::array<int, 3>{34, 40, 30}));
  EXPECT_EQ(rgb(image, 236), (std::array<int, 3>{124, 55, 23}));
  EXPECT_EQ(rgb(image, 254), (std::array<int, 3>{3, 0, 0}));
}

TEST(BmpCorpus, OspreyWidestTexture) {
  GB_REQUIRE_CORPUS(corpus);
  gb::Image image = gb::read_bmp(corpus / "hl-sources/osprey/textures/osprey/fuselage_toptest.bmp");
  EXPECT_EQ(image.width, 348);
  EXPECT_EQ(image.height, 38);
  EXPECT_EQ(pixel(image, 0, 0), 96);
  EXPECT_EQ(pixel(image, 347, 37), 90);
  EXPECT_EQ(pixel(image, 200, 10), 175);
  EXPECT_EQ(rgb(image, 96), (std::array<int, 3>{110, 107, 87}));
  EXPECT_EQ(rgb(image, 100), (std::array<int, 3>{123, 81, 52}));
  EXPECT_EQ(rgb(image, 175), (std::array<int, 3>{165, 131, 89}));
}

// 95 corpus files have exactly the header the writer produces (checked in Python); those
// must come back byte for byte. The others (biClrUsed 0 with biSizeImage set, or a resolution
// and non-zero palette pad bytes) must still decode to the same image after rewriting.
TEST(BmpCorpus, WriteOfReadIsByteIdenticalForStandardHeaders) {
  GB_REQUIRE_CORPUS(corpus);
  int standard = 0;
  for (const fs::path& file : corpus_bmps(corpus)) {
    SCOPED_TRACE(file.string());
    std::string bytes = gb::read_file(file);
    gb::Image image = gb::parse_bmp(bytes, file.string());
    std::string written = gb::write_bmp(image);
    if (has_standard_header(bytes)) {
      ++standard;
      EXPECT_TRUE(written == bytes);
    } else {
      EXPECT_FALSE(written == bytes);
    }
    gb::Image again = gb::parse_bmp(written, "rewritten.bmp");
    again.name = image.name;
    EXPECT_TRUE(again == image);
  }
  EXPECT_EQ(standard, 95);
}

} // namespace

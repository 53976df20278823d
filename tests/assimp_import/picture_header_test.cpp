// picture_header.h: the size a PNG or JPEG claims, read before decoding, on every corpus
// picture (against what OpenImageIO decodes) and on headers damaged here; and read_image /
// decode_image refusing a damaged header at its byte.
#include "core/error.h"
#include "core/files.h"
#include "core/strings.h"
#include "importers/image/image_reader.h"
#include "importers/image/picture_header.h"
#include "tests/support/test_support.h"

#include <gtest/gtest.h>

namespace gb::test {
namespace {

namespace fs = std::filesystem;

std::span<const uint8_t> bytes_of(const std::string& text) {
  return {reinterpret_cast<const uint8_t*>(text.data()), text.size()};
}

TEST(PictureHeader, CorpusPicturesSayTheSizeTheyDecodeTo) {
  GB_REQUIRE_CORPUS(corpus);
  int png = 0, jpeg = 0;
  for (const auto& entry : fs::recursive_directory_iterator(corpus)) {
    const std::string ext = to_lower_ascii(entry.path().extension().string());
    if (ext != ".png" && ext != ".jpg" && ext != ".jpeg") continue;
    const std::string bytes = read_file(entry.path());
    const std::optional<PictureHeader> header = read_picture_header(bytes_of(bytes));
    ASSERT_TRUE(header) << entry.path();
    const Image image = read_image(entry.path());
    EXPECT_EQ(int(header->width), image.width) << entry.path();
    EXPECT_EQ(int(header->height), image.height) << entry.path();
    EXPECT_EQ(picture_size_problem(bytes_of(bytes)), "") << entry.path();
    ++(ext == ".png" ? png : jpeg);
  }
  EXPECT_GE(png, 1);
  EXPECT_GE(jpeg, 2);
}

TEST(PictureHeader, OtherBytesHaveNoHeader) {
  EXPECT_FALSE(read_picture_header(bytes_of("BM not a png")));
  EXPECT_FALSE(read_picture_header(bytes_of("")));
  EXPECT_FALSE(read_picture_header(bytes_of(std::string("\xff\xd8\xff\xd9", 4)))); // no SOF
}

std::string png_of_size(uint32_t width, uint32_t height) {
  std::string png("\x89PNG\r\n\x1a\n\0\0\0\x0dIHDR", 16);
  for (uint32_t value : {width, height})
    for (int shift = 24; shift >= 0; shift -= 8) png += char(value >> shift);
  return png + std::string("\x08\x06\0\0\0", 5);
}

std::string jpeg_of_size(uint16_t width, uint16_t height) {
  std::string jpeg("\xff\xd8\xff\xe0\0\x04xx\xff\xc2\0\x0b\x08", 13); // APP0, then SOF2
  jpeg += char(height >> 8), jpeg += char(height), jpeg += char(width >> 8), jpeg += char(width);
  return jpeg + std::string("\x01\x01\x11\0", 4);
}

TEST(PictureHeader, AbsurdSizesAreProblemsAtTheirByte) {
  EXPECT_EQ(picture_size_problem(bytes_of(png_of_size(0, 0))),
            "byte 16 of the PNG: the image is 0 x 0");
  EXPECT_EQ(picture_size_problem(bytes_of(png_of_size(100000, 1)))
                .rfind("byte 16 of the PNG: the image is 100000 x 1, more than 16384", 0),
            0u);
  EXPECT_EQ(picture_size_problem(bytes_of(png_of_size(16384, 16384))), "");
  EXPECT_EQ(picture_size_problem(bytes_of(jpeg_of_size(300, 200))), "");
  const std::optional<PictureHeader> jpeg = read_picture_header(bytes_of(jpeg_of_size(300, 200)));
  ASSERT_TRUE(jpeg);
  EXPECT_EQ(jpeg->width, 300u);
  EXPECT_EQ(jpeg->height, 200u);
  EXPECT_EQ(picture_size_problem(bytes_of(jpeg_of_size(0, 5))),
            "byte 13 of the JPEG: the image is 0 x 5");
  EXPECT_NE(picture_size_problem(bytes_of(jpeg_of_size(60000, 60000))), "");
  // A PNG cut inside its signature's chunk: no IHDR is a 0 x 0 image.
  EXPECT_EQ(picture_size_problem(bytes_of(png_of_size(8, 8).substr(0, 20))),
            "byte 16 of the PNG: the image is 0 x 0");
}

TEST(PictureHeader, ReadersRefuseADamagedHeaderBeforeDecoding) {
  const fs::path dir = scratch_dir("picture_header");
  const fs::path wide = dir / "wide.png";
  write_file_atomic(wide, png_of_size(100000, 1));
  try {
    read_image(wide);
    FAIL() << "read";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("wide.png: byte 16 of the PNG"), std::string::npos)
        << e.what();
  }
  try {
    decode_image(bytes_of(png_of_size(0, 0)), "embedded.png");
    FAIL() << "decoded";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("embedded.png: byte 16 of the PNG: the image is 0 x 0"),
              std::string::npos)
        << e.what();
  }
}

} // namespace
} // namespace gb::test

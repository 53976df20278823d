// read_image / decode_image: sizes of real files, RGBA8 conversion of grey, grey+alpha,
// 16-bit and float images (written here with OpenImageIO), unassociated alpha, memory equals
// file, and errors naming the file.
#include "core/error.h"
#include "core/files.h"
#include "importers/image/image_reader.h"
#include "tests/support/test_support.h"

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

namespace gb::test {
namespace {

namespace fs = std::filesystem;

std::span<const uint8_t> bytes_of(const std::string& text) {
  return {reinterpret_cast<const uint8_t*>(text.data()), text.size()};
}

template <typename T>
void write_with_oiio(const fs::path& file, int width, int height, int channels, OIIO::TypeDesc type,
                     const std::vector<T>& samples) {
  auto out = OIIO::ImageOutput::create(file.string());
  ASSERT_TRUE(out) << file;
  OIIO::ImageSpec spec(width, height, channels, type);
  spec.attribute("oiio:UnassociatedAlpha", 1); // the samples as given, not un-premultiplied

  ASSERT_TRUE(out->open(file.string(), spec)) << out->geterror();
  ASSERT_TRUE(out->write_image(type, samples.data())) << out->geterror();
  out->close();
}

std::string error_of(const fs::path& file) {
  try {
    read_image(file);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(ImageReader, CorpusFilesDecodeToTheirSizes) {
  GB_REQUIRE_CORPUS(corpus);
  struct Case {
    const char* path;
    int width, height;
  };
  for (const Case& c :
       {Case{"gltf/TextureCoordinateTest/glTF/TextureCoordinateTemplate.png", 512, 512},
        Case{"obj/spider/SpiderTex.jpg", 249, 250},
        Case{"gltf/CesiumMan/glTF/CesiumMan.jpg", 1024, 1024},
        Case{"smd/holygrail.tga", 256, 512}}) {
    SCOPED_TRACE(c.path);
    const Image image = read_image(corpus / c.path);
    EXPECT_EQ(image.name, fs::path(c.path).filename().string());
    EXPECT_EQ(image.format, PixelFormat::Rgba8);
    if (c.width > 0) {
      EXPECT_EQ(image.width, c.width);
      EXPECT_EQ(image.height, c.height);
    }
    EXPECT_EQ(image.pixels.size(), size_t(image.width) * size_t(image.height) * 4);
    // Memory gives the same image as the file.
    const std::string bytes = read_file(corpus / c.path);
    EXPECT_EQ(decode_image(bytes_of(bytes), image.name), image);
  }
  // JPEG has no alpha: every pixel opaque.
  const Image jpeg = read_image(corpus / "obj/spider/SpiderTex.jpg");
  for (size_t i = 3; i < jpeg.pixels.size(); i += 4) ASSERT_EQ(jpeg.pixels[i], 255);
}

TEST(ImageReader, GreyAlphaSixteenBitAndFloatBecomeRgba8) {
  const fs::path dir = scratch_dir("image_reader_conversions");
  write_with_oiio<uint8_t>(dir / "grey.png", 2, 1, 1, OIIO::TypeDesc::UINT8, {10, 200});
  write_with_oiio<uint8_t>(dir / "grey_alpha.png", 1, 1, 2, OIIO::TypeDesc::UINT8, {90, 128});
  write_with_oiio<uint16_t>(dir / "deep.png", 1, 1, 3, OIIO::TypeDesc::UINT16, {65535, 32896, 0});
  write_with_oiio<float>(dir / "float.tif", 1, 1, 4, OIIO::TypeDesc::FLOAT,
                         {1.0f, 0.5f, 2.0f, 0.25f});
  // Red under fully transparent alpha: kept, not premultiplied away.
  write_with_oiio<uint8_t>(dir / "cutout.png", 2, 1, 4, OIIO::TypeDesc::UINT8,
                           {255, 0, 0, 0, 0, 255, 0, 255});
  EXPECT_EQ(read_image(dir / "grey.png").pixels,
            (std::vector<uint8_t>{10, 10, 10, 255, 200, 200, 200, 255}));
  EXPECT_EQ(read_image(dir / "grey_alpha.png").pixels, (std::vector<uint8_t>{90, 90, 90, 128}));
  EXPECT_EQ(read_image(dir / "deep.png").pixels, (std::vector<uint8_t>{255, 128, 0, 255}));
  const Image f = read_image(dir / "float.tif");
  ASSERT_EQ(f.pixels.size(), 4u);
  EXPECT_EQ(f.pixels[0], 255);
  EXPECT_NEAR(f.pixels[1], 128, 1);
  EXPECT_EQ(f.pixels[2], 255) << "clamped";
  EXPECT_NEAR(f.pixels[3], 64, 1);
  EXPECT_EQ(read_image(dir / "cutout.png").pixels,
            (std::vector<uint8_t>{255, 0, 0, 0, 0, 255, 0, 255}));
  // Top row first.
  write_with_oiio<uint8_t>(dir / "rows.png", 1, 2, 1, OIIO::TypeDesc::UINT8, {1, 2});
  const Image rows = read_image(dir / "rows.png");
  EXPECT_EQ(rows.pixels[0], 1);
  EXPECT_EQ(rows.pixels[4], 2);
}

TEST(ImageReader, DamagedFilesFailNamingTheFile) {
  const fs::path dir = scratch_dir("image_reader_errors");
  write_with_oiio<uint8_t>(dir / "good.png", 64, 64, 3, OIIO::TypeDesc::UINT8,
                           std::vector<uint8_t>(64 * 64 * 3, 77));
  const std::string good = read_file(dir / "good.png");
  write_file_atomic(dir / "truncated.png", good.substr(0, good.size() / 2));
  write_file_atomic(dir / "garbage.png", std::string(300, 'x'));
  write_file_atomic(dir / "garbage.bin", std::string(300, 'x'));
  for (const char* name : {"truncated.png", "garbage.png", "garbage.bin", "missing.png"}) {
    const std::string message = error_of(dir / name);
    EXPECT_NE(message.find((dir / name).string()), std::string::npos) << name << ": " << message;
  }
  for (const std::string& bytes : {good.substr(0, good.size() / 2), std::string(300, 'x')}) {
    try {
      decode_image(bytes_of(bytes), "embedded.png");
      ADD_FAILURE() << "decoded";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("embedded.png"), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW(decode_image({}, "empty.png"), Error);
  // More than 16384 pixels on a side.
  write_with_oiio<uint8_t>(dir / "wide.png", 16385, 1, 1, OIIO::TypeDesc::UINT8,
                           std::vector<uint8_t>(16385, 0));
  EXPECT_NE(error_of(dir / "wide.png").find("16384"), std::string::npos);
}

TEST(ImageReader, MemoryNeedsNoFileOfThatName) {
  const fs::path dir = scratch_dir("image_reader_memory");
  write_with_oiio<uint8_t>(
      dir / "tile.tga", 3, 2, 4, OIIO::TypeDesc::UINT8,
      {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24});
  const std::string bytes = read_file(dir / "tile.tga");
  const Image from_memory = decode_image(bytes_of(bytes), "nowhere/tile.tga");
  EXPECT_EQ(from_memory.name, "tile.tga");
  Image from_file = read_image(dir / "tile.tga");
  EXPECT_EQ(from_memory, from_file);
  EXPECT_EQ(from_file.pixels[4 * 3 + 0], 13); // second row starts with texel (13, 14, 15, 16)
}

} // namespace
} // namespace gb::test

// quantize_to_palette: exact palettes, the masked index, libimagequant's determinism and
// quality on real textures.
#include "core/error.h"
#include "core/textures/image_compare.h"
#include "core/textures/palette.h"
#include "core/textures/resize.h"
#include "tests/support/test_support.h"
#include "tests/textures/test_images.h"

#include <random>
#include <set>
#include <thread>

#include <gtest/gtest.h>

extern "C" int omp_get_max_threads(void);
extern "C" void omp_set_num_threads(int);

namespace gb {
namespace {

using test::make_rgba;
using test::Texel;
using test::texel_at;

// `count` distinct colours from a fixed seed.
std::vector<Texel> distinct_colours(int count, uint8_t alpha) {
  std::mt19937 rng(1234);
  std::set<uint32_t> seen;
  std::vector<Texel> out;
  while (int(out.size()) < count) {
    const uint32_t rgb = rng() & 0xffffffu;
    if (seen.insert(rgb).second)
      out.push_back({uint8_t(rgb >> 16), uint8_t(rgb >> 8), uint8_t(rgb), alpha});
  }
  return out;
}

// Scattered over the image so that first appearance is not just a raster of the list.
Image image_of_colours(const std::vector<Texel>& colours, int width, int height) {
  return make_rgba(width, height,
                   [&](int x, int y) { return colours[size_t(x * 7 + y * 13) % colours.size()]; });
}

// Every texel's palette colour (or the mask) is exactly its source colour.
void expect_exact(const Image& rgba, const PaletteResult& result, uint8_t threshold = 128) {
  ASSERT_EQ(result.image.format, PixelFormat::Indexed8);
  ASSERT_EQ(result.image.width, rgba.width);
  ASSERT_EQ(result.image.height, rgba.height);
  for (int y = 0; y < rgba.height; ++y)
    for (int x = 0; x < rgba.width; ++x) {
      const Texel t = texel_at(rgba, x, y);
      const int index = result.image.pixels[size_t(y * rgba.width + x)];
      if (t[3] < threshold) {
        ASSERT_EQ(index, kMaskedIndex);
        continue;
      }
      if (result.masked) {
        ASSERT_NE(index, kMaskedIndex);
      }
      for (int c = 0; c < 3; ++c)
        ASSERT_EQ(result.image.palette[size_t(index * 3 + c)], t[size_t(c)]) << x << "," << y;
    }
}

TEST(Palette, FewColoursAreKeptExactly) {
  const Image rgba = image_of_colours(distinct_colours(200, 255), 40, 30);
  const PaletteResult result = quantize_to_palette(rgba);
  EXPECT_FALSE(result.masked);
  EXPECT_EQ(result.colors, 200);
  expect_exact(rgba, result);
  EXPECT_EQ(result.image.palette[200 * 3], 0); // unused entries 0
}

TEST(Palette, ExactlyTwoHundredFiftySixColoursAreKept) {
  const Image rgba = image_of_colours(distinct_colours(256, 255), 64, 64);
  const PaletteResult result = quantize_to_palette(rgba);
  EXPECT_EQ(result.colors, 256);
  expect_exact(rgba, result);
}

TEST(Palette, ExactOrderIsFirstAppearance) {
  const Image rgba = make_rgba(3, 1, [](int x, int) {
    return x == 1 ? Texel{1, 2, 3, 255} : Texel{9, 8, 7, 255};
  });
  const PaletteResult result = quantize_to_palette(rgba);
  EXPECT_EQ(result.image.pixels, (std::vector<uint8_t>{0, 1, 0}));
  EXPECT_EQ(result.image.palette[0], 9);
  EXPECT_EQ(result.image.palette[3], 1);
}

TEST(Palette, MaskedTexelsTakeIndex255) {
  std::vector<Texel> colours = distinct_colours(255, 255);
  colours.push_back({40, 50, 60, 127}); // below the threshold: transparent
  colours.push_back({70, 80, 90, 0});
  const Image rgba = image_of_colours(colours, 50, 40);
  const PaletteResult result = quantize_to_palette(rgba);
  EXPECT_TRUE(result.masked);
  EXPECT_EQ(result.colors, 256);
  EXPECT_EQ(result.image.palette[255 * 3 + 0], 0);
  EXPECT_EQ(result.image.palette[255 * 3 + 1], 0);
  EXPECT_EQ(result.image.palette[255 * 3 + 2], 255);
  expect_exact(rgba, result);
}

TEST(Palette, ThresholdIsAnOption) {
  const Image rgba = make_rgba(2, 1, [](int x, int) {
    return Texel{10, 20, 30, uint8_t(x ? 200 : 255)};
  });
  EXPECT_FALSE(quantize_to_palette(rgba).masked);
  PaletteOptions options;
  options.alpha_threshold = 201;
  const PaletteResult result = quantize_to_palette(rgba, options);
  EXPECT_TRUE(result.masked);
  expect_exact(rgba, result, 201);
}

// A smooth two-axis gradient with a transparent disc: far more than 256 colours.
Image masked_gradient() {
  return make_rgba(96, 80, [](int x, int y) {
    const int dx = x - 40, dy = y - 40;
    const uint8_t alpha = dx * dx + dy * dy < 400 ? 0 : 255;
    return Texel{uint8_t(x * 2 + 40), uint8_t(y * 3), uint8_t(255 - x - y), alpha};
  });
}

TEST(Palette, MaskedManyColoursQuantiseOpaqueTexelsInto255) {
  const Image rgba = masked_gradient();
  const PaletteResult result = quantize_to_palette(rgba);
  ASSERT_TRUE(result.masked);
  EXPECT_LE(result.colors, 256);
  EXPECT_GT(result.colors, 100); // a gradient uses most of the palette
  for (size_t i = 0; i < rgba.pixels.size() / 4; ++i)
    ASSERT_EQ(rgba.pixels[i * 4 + 3] == 0, result.image.pixels[i] == kMaskedIndex) << i;
  // No palette colour drifted towards the transparent texels' black.
  const double psnr = psnr_rgb(rgba, indexed_to_rgba(result.image, true));
  EXPECT_GT(psnr, 35.0);
}

TEST(Palette, QuantiserIsDeterministic) {
  const Image rgba = masked_gradient();
  const PaletteResult first = quantize_to_palette(rgba);
  EXPECT_EQ(quantize_to_palette(rgba).image, first.image);
  // The caller's OpenMP team size must not matter, nor other threads quantising at once.
  const int team = omp_get_max_threads();
  omp_set_num_threads(4);
  EXPECT_EQ(quantize_to_palette(rgba).image, first.image);
  omp_set_num_threads(team);
  PaletteResult in_threads[2];
  std::thread a([&] { in_threads[0] = quantize_to_palette(rgba); });
  std::thread b([&] { in_threads[1] = quantize_to_palette(rgba); });
  a.join();
  b.join();
  EXPECT_EQ(in_threads[0].image, first.image);
  EXPECT_EQ(in_threads[1].image, first.image);
}

TEST(Palette, DitheringIsAnOption) {
  const Image rgba = masked_gradient();
  PaletteOptions options;
  options.dither = true;
  const PaletteResult dithered = quantize_to_palette(rgba, options);
  EXPECT_NE(dithered.image.pixels, quantize_to_palette(rgba).image.pixels);
  for (size_t i = 0; i < rgba.pixels.size() / 4; ++i)
    ASSERT_EQ(rgba.pixels[i * 4 + 3] == 0, dithered.image.pixels[i] == kMaskedIndex) << i;
}

TEST(Palette, RefusesIndexedInput) {
  const Image indexed = test::indexed_image("skin.bmp", 2, 2);
  EXPECT_THROW(quantize_to_palette(indexed), Error);
}

// Real textures: libimagequant at speed 1 keeps them well above what banding would cost.
// The floors sit a little under what was measured (see bench/palette/README.md).
TEST(PaletteCorpus, RealTexturesQuantiseWell) {
  GB_REQUIRE_CORPUS(corpus);
  struct Case {
    const char* path;
    double floor_db;
  };
  for (const Case& c :
       {Case{"gltf/CesiumMan/glTF/CesiumMan.jpg", 52.0}, Case{"obj/spider/drkwood2.jpg", 44.0}}) {
    SCOPED_TRACE(c.path);
    const Image resized = resize_to_power_of_two(test::read_rgba(corpus / c.path));
    const PaletteResult result = quantize_to_palette(resized);
    EXPECT_GT(result.colors, 200);
    EXPECT_GT(psnr_rgb(resized, indexed_to_rgba(result.image, result.masked)), c.floor_db);
    EXPECT_EQ(quantize_to_palette(resized).image, result.image);
  }
}

// The glTF sample's UV template is a 512x512 RGBA PNG of few colours: kept exactly.
TEST(PaletteCorpus, FewColourTextureIsExact) {
  GB_REQUIRE_CORPUS(corpus);
  const Image rgba =
      test::read_rgba(corpus / "gltf/TextureCoordinateTest/glTF/TextureCoordinateTemplate.png");
  const PaletteResult result = quantize_to_palette(rgba);
  EXPECT_LE(result.colors, 256);
  expect_exact(rgba, result);
}

} // namespace
} // namespace gb

// resize_to_power_of_two: target sizes, linear-light filtering, no fringes from transparency.
#include "core/error.h"
#include "core/textures/resize.h"
#include "tests/textures/test_images.h"

#include <algorithm>

#include <gtest/gtest.h>

namespace gb {
namespace {

using test::make_rgba;
using test::Texel;
using test::texel_at;

TEST(PowerOfTwoSize, NearestInLog2Terms) {
  EXPECT_EQ(power_of_two_size(37, 512), 32);
  EXPECT_EQ(power_of_two_size(35, 512), 32);
  EXPECT_EQ(power_of_two_size(48, 512), 64);
  EXPECT_EQ(power_of_two_size(45, 512), 32); // 45 < 32 * sqrt(2) = 45.25
  EXPECT_EQ(power_of_two_size(46, 512), 64);
  EXPECT_EQ(power_of_two_size(64, 512), 64);
  EXPECT_EQ(power_of_two_size(250, 512), 256);
}

TEST(PowerOfTwoSize, LimitsAndFloor) {
  EXPECT_EQ(power_of_two_size(1000, 512), 512);
  EXPECT_EQ(power_of_two_size(1000, 300), 256); // the limit is rounded down to a power of two
  EXPECT_EQ(power_of_two_size(3, 512), 8);
  EXPECT_EQ(power_of_two_size(1, 512), 8);
  EXPECT_EQ(power_of_two_size(100, 4), 8); // the floor of 8 wins
  EXPECT_EQ(power_of_two_size(2000000000, 1 << 30), 1 << 30);
}

TEST(ResizeToPowerOfTwo, OddSizeBecomesNearestPowers) {
  const Image src = make_rgba(37, 35, [](int x, int y) {
    return Texel{uint8_t(x * 6), uint8_t(y * 7), 90, 255};
  });
  const Image out = resize_to_power_of_two(src);
  EXPECT_EQ(out.width, 32);
  EXPECT_EQ(out.height, 32);
  EXPECT_EQ(out.format, PixelFormat::Rgba8);
  EXPECT_EQ(out.name, src.name);
  ASSERT_EQ(out.pixels.size(), 32u * 32u * 4u);
  // A smooth ramp stays a ramp: the corners keep their colours within a few steps.
  EXPECT_NEAR(texel_at(out, 0, 0)[0], texel_at(src, 0, 0)[0], 8);
  EXPECT_NEAR(texel_at(out, 31, 31)[0], texel_at(src, 36, 34)[0], 8);
  EXPECT_NEAR(texel_at(out, 31, 31)[1], texel_at(src, 36, 34)[1], 8);
  EXPECT_EQ(texel_at(out, 16, 16)[3], 255);
}

TEST(ResizeToPowerOfTwo, ImageAtTargetSizeIsUnchanged) {
  const Image src = make_rgba(64, 16, [](int x, int y) {
    return Texel{uint8_t(x * 3), uint8_t(y), uint8_t(x ^ y), uint8_t(x * 4)};
  });
  EXPECT_EQ(resize_to_power_of_two(src), src);
}

TEST(ResizeToPowerOfTwo, LargeImageIsCappedAtMaxSize) {
  const Image src = make_rgba(300, 1000, [](int, int) { return Texel{10, 20, 30, 255}; });
  const Image out = resize_to_power_of_two(src, 128);
  EXPECT_EQ(out.width, 128);
  EXPECT_EQ(out.height, 128);
  EXPECT_EQ(texel_at(out, 64, 64), (Texel{10, 20, 30, 255})); // flat stays flat
}

TEST(ResizeToPowerOfTwo, FiltersInLinearLight) {
  // Black/white texel checker, halved: each output texel averages equal amounts of both.
  // Half the light is sRGB 188; averaging the encoded values would give 128.
  const Image checker = make_rgba(64, 64, [](int x, int y) {
    const uint8_t v = (x + y) % 2 ? 255 : 0;
    return Texel{v, v, v, 255};
  });
  const Image out = resize_to_power_of_two(checker, 32);
  ASSERT_EQ(out.width, 32);
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 32; ++x) {
      const Texel t = texel_at(out, x, y);
      // The filter is cut off at the borders (no wrapping: atlases do not tile), which
      // leaves the outer three texels a few steps off.
      const bool interior = std::min({x, y, 31 - x, 31 - y}) >= 3;
      ASSERT_NEAR(t[0], 188, interior ? 1 : 8) << x << "," << y;
      ASSERT_EQ(t[0], t[1]);
      ASSERT_EQ(t[0], t[2]);
    }
}

TEST(ResizeToPowerOfTwo, TransparentTexelsLendNoColour) {
  // Opaque red on the left, transparent black on the right: texels on the border get
  // partial alpha, but their colour must stay red, not red darkened towards black.
  const Image src = make_rgba(37, 35, [](int x, int) {
    return x < 18 ? Texel{255, 0, 0, 255} : Texel{0, 0, 0, 0};
  });
  const Image out = resize_to_power_of_two(src);
  int partial = 0;
  for (int y = 0; y < out.height; ++y)
    for (int x = 0; x < out.width; ++x) {
      const Texel t = texel_at(out, x, y);
      if (t[3] == 0) {
        EXPECT_EQ(t, (Texel{0, 0, 0, 0}));
        continue;
      }
      if (t[3] < 250) ++partial;
      ASSERT_GE(t[0], 254) << x << "," << y << " alpha " << int(t[3]);
      ASSERT_LE(t[1], 1);
      ASSERT_LE(t[2], 1);
    }
  EXPECT_GT(partial, 0) << "the border should have been blended";
}

TEST(ResizeToPowerOfTwo, GrowsSmallImages) {
  const Image src = make_rgba(3, 5, [](int, int) { return Texel{200, 100, 50, 255}; });
  const Image out = resize_to_power_of_two(src);
  EXPECT_EQ(out.width, 8);
  EXPECT_EQ(out.height, 8);
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 8; ++x) EXPECT_EQ(texel_at(out, x, y), (Texel{200, 100, 50, 255}));
}

TEST(ResizeToPowerOfTwo, RefusesIndexedAndMalformedImages) {
  const Image indexed = test::indexed_image("skin.bmp", 4, 4);
  EXPECT_THROW(resize_to_power_of_two(indexed), Error);
  Image short_pixels = make_rgba(5, 5, [](int, int) { return Texel{1, 2, 3, 4}; });
  short_pixels.pixels.pop_back();
  try {
    resize_to_power_of_two(short_pixels);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.where().file, "test.png");
  }
}

} // namespace
} // namespace gb

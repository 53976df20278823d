// resample_rgba against OpenImageIO's ImageBufAlgo::resize, whose filters it applies one
// axis at a time.
#include "core/textures/resample.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <gtest/gtest.h>

namespace gb {
namespace {

// Texels of varied detail: a smooth field plus texel-level noise from a fixed formula.
std::vector<float> test_texels(int width, int height) {
  std::vector<float> texels(size_t(width) * size_t(height) * 4);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      for (int c = 0; c < 4; ++c) {
        const double smooth = 0.5 + 0.4 * std::sin(x * 0.21 + c) * std::cos(y * 0.17 - c);
        const double noise = ((x * 73 + y * 151 + c * 31) % 17) / 170.0;
        texels[(size_t(y) * size_t(width) + size_t(x)) * 4 + size_t(c)] = float(smooth + noise);
      }
  return texels;
}

std::vector<float> oiio_resize(std::vector<float> texels, int width, int height, int dst_width,
                               int dst_height) {
  const OIIO::ImageBuf src(OIIO::ImageSpec(width, height, 4, OIIO::TypeDesc::FLOAT), texels.data());
  OIIO::ImageBuf dst(OIIO::ImageSpec(dst_width, dst_height, 4, OIIO::TypeDesc::FLOAT));
  EXPECT_TRUE(OIIO::ImageBufAlgo::resize(dst, src, "", 0.0f, {}, 1));
  std::vector<float> out(size_t(dst_width) * size_t(dst_height) * 4);
  dst.get_pixels(OIIO::ROI::All(), OIIO::TypeDesc::FLOAT, out.data());
  return out;
}

// Largest difference over texels at least `margin` texels from every border.
float max_difference(const std::vector<float>& a, const std::vector<float>& b, int width,
                     int height, int margin) {
  float worst = 0.0f;
  for (int y = margin; y < height - margin; ++y)
    for (int x = margin; x < width - margin; ++x)
      for (size_t c = 0; c < 4; ++c) {
        const size_t i = (size_t(y) * size_t(width) + size_t(x)) * 4 + c;
        worst = std::max(worst, std::abs(a[i] - b[i]));
      }
  return worst;
}

struct SizeCase {
  int width, height, dst_width, dst_height;
};

// Shrinking, the case that matters (large sources), agrees with ImageBufAlgo::resize to float
// precision away from the borders. Growing uses another filter (resample.h says why).
TEST(Resample, ShrinkingMatchesOpenImageIOResize) {
  for (const SizeCase& s : {SizeCase{37, 35, 32, 32}, SizeCase{100, 90, 64, 64},
                            SizeCase{300, 200, 256, 128}, SizeCase{400, 300, 256, 256}}) {
    SCOPED_TRACE(std::to_string(s.width) + "x" + std::to_string(s.height));
    const std::vector<float> texels = test_texels(s.width, s.height);
    const std::vector<float> ours =
        resample_rgba(texels, s.width, s.height, s.dst_width, s.dst_height);
    const std::vector<float> theirs =
        oiio_resize(texels, s.width, s.height, s.dst_width, s.dst_height);
    ASSERT_EQ(ours.size(), theirs.size());
    EXPECT_LT(max_difference(ours, theirs, s.dst_width, s.dst_height, 3), 1e-4f);
    EXPECT_LT(max_difference(ours, theirs, s.dst_width, s.dst_height, 0), 0.05f);
  }
}

TEST(Resample, GrowingInterpolates) {
  // A ramp along x grown 20 -> 32 stays a ramp (texel centres map to (d + 0.5) * 20 / 32 - 0.5),
  // and a flat field stays flat.
  std::vector<float> ramp(20 * 12 * 4);
  for (size_t i = 0; i < ramp.size(); ++i) ramp[i] = i % 4 == 3 ? 0.75f : float(i / 4 % 20) / 19.0f;
  const std::vector<float> out = resample_rgba(ramp, 20, 12, 32, 16);
  ASSERT_EQ(out.size(), 32u * 16u * 4u);
  for (int y = 0; y < 16; ++y)
    for (int x = 2; x < 30; ++x) {
      const float* t = &out[(size_t(y) * 32 + size_t(x)) * 4];
      const float expected = float(((x + 0.5) * 20.0 / 32.0 - 0.5) / 19.0);
      ASSERT_NEAR(t[0], expected, 1e-5f) << x << "," << y;
      ASSERT_NEAR(t[3], 0.75f, 1e-5f);
    }
}

TEST(Resample, AxisThatKeepsItsSizeIsCopied) {
  const std::vector<float> texels = test_texels(64, 48);
  const std::vector<float> out = resample_rgba(texels, 64, 48, 64, 64);
  // Along x nothing moves: a column of the output depends only on the same source column.
  const std::vector<float> narrow = [&] {
    std::vector<float> column(48 * 4);
    for (int y = 0; y < 48; ++y)
      std::copy_n(&texels[(size_t(y) * 64 + 10) * 4], 4, &column[size_t(y) * 4]);
    return resample_rgba(column, 1, 48, 1, 64);
  }();
  for (int y = 0; y < 64; ++y)
    for (size_t c = 0; c < 4; ++c)
      ASSERT_FLOAT_EQ(out[(size_t(y) * 64 + 10) * 4 + c], narrow[size_t(y) * 4 + c]);
}

} // namespace
} // namespace gb

// The sRGB transfer functions against the IEC 61966-2-1 formulas.
#include "core/textures/srgb.h"

#include <cmath>

#include <gtest/gtest.h>

namespace gb {
namespace {

int encoded_by_formula(double l) {
  const double c = l <= 0.0031308 ? l * 12.92 : 1.055 * std::pow(l, 1.0 / 2.4) - 0.055;
  return int(std::lround(c * 255.0));
}

TEST(Srgb, EncodingRoundsAsTheFormula) {
  int differences = 0;
  for (int i = 0; i <= 200000; ++i) {
    const float l = float(i) / 200000.0f;
    differences += int(linear_to_srgb(l)) != encoded_by_formula(l);
  }
  // The two pieces of the standard meet at slightly different points (0.04045 encoded vs
  // 0.0031308 linear); values between them may round either way.
  EXPECT_LE(differences, 2);
}

TEST(Srgb, EveryByteRoundTrips) {
  for (int b = 0; b < 256; ++b) EXPECT_EQ(linear_to_srgb(srgb_to_linear(uint8_t(b))), b);
  EXPECT_FLOAT_EQ(srgb_to_linear(0), 0.0f);
  EXPECT_FLOAT_EQ(srgb_to_linear(255), 1.0f);
  EXPECT_NEAR(srgb_to_linear(188), 0.5f, 0.003f);
}

TEST(Srgb, OutOfRangeIsClamped) {
  EXPECT_EQ(linear_to_srgb(-1.0f), 0);
  EXPECT_EQ(linear_to_srgb(7.0f), 255);
  EXPECT_EQ(linear_to_srgb(std::nanf("")), 0);
  EXPECT_EQ(unit_to_byte(0.5f), 128);
  EXPECT_EQ(unit_to_byte(std::nanf("")), 0);
}

} // namespace
} // namespace gb

#include "core/textures/srgb.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace gb {
namespace {

// The sRGB decoding of an encoded value in [0, 1].
double decoded(double c) {
  return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

std::array<float, 256> make_decode_table() {
  std::array<float, 256> table{};
  for (int i = 0; i < 256; ++i) table[size_t(i)] = float(decoded(i / 255.0));
  return table;
}

// Clamped to [0, 1]; NaN (a damaged material factor) becomes 0.
double unit_interval(float value) {
  return value > 0.0f ? std::min(double(value), 1.0) : 0.0;
}

} // namespace

float srgb_to_linear(uint8_t encoded) {
  static const std::array<float, 256> table = make_decode_table();
  return table[encoded];
}

uint8_t linear_to_srgb(float linear) {
  // The linear values where the encoding crosses k + 0.5 (k = 0..254): counting those at or
  // below a value rounds exactly as encoding it and rounding would, without a pow per call.
  static const std::array<double, 255> thresholds = [] {
    std::array<double, 255> t{};
    for (size_t k = 0; k < t.size(); ++k) t[k] = decoded((double(k) + 0.5) / 255.0);
    return t;
  }();
  const double l = unit_interval(linear);
  return uint8_t(std::upper_bound(thresholds.begin(), thresholds.end(), l) - thresholds.begin());
}

uint8_t unit_to_byte(float value) {
  return uint8_t(std::lround(unit_interval(value) * 255.0));
}

} // namespace gb

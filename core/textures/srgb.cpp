#include "core/textures/srgb.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace gb {
namespace {

std::array<float, 256> make_decode_table() {
  std::array<float, 256> table{};
  for (int i = 0; i < 256; ++i) {
    const double c = i / 255.0;
    table[size_t(i)] = float(c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4));
  }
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
  const double l = unit_interval(linear);
  const double c = l <= 0.0031308 ? l * 12.92 : 1.055 * std::pow(l, 1.0 / 2.4) - 0.055;
  return uint8_t(std::lround(c * 255.0));
}

uint8_t unit_to_byte(float value) {
  return uint8_t(std::lround(unit_interval(value) * 255.0));
}

} // namespace gb

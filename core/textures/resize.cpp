#include "core/textures/resize.h"

#include "core/textures/resample.h"
#include "core/textures/srgb.h"
#include "core/textures/texture_checks.h"

#include <algorithm>
#include <cstdint>
#include <vector>

namespace gb {
namespace {

constexpr int kMinSize = 8;

// Largest power of two <= n (n >= 1).
int floor_power_of_two(int n) {
  int p = 1;
  while (p <= n / 2) p *= 2;
  return p;
}

// Four floats per texel: linear RGB times alpha, then alpha.
std::vector<float> premultiplied_linear(const Image& rgba) {
  std::vector<float> out(rgba.pixels.size());
  for (size_t i = 0; i < rgba.pixels.size(); i += 4) {
    const float alpha = rgba.pixels[i + 3] / 255.0f;
    for (size_t c = 0; c < 3; ++c) out[i + c] = srgb_to_linear(rgba.pixels[i + c]) * alpha;
    out[i + 3] = alpha;
  }
  return out;
}

void encode_premultiplied(const std::vector<float>& linear, Image& out) {
  out.pixels.assign(linear.size(), 0);
  for (size_t i = 0; i < linear.size(); i += 4) {
    const uint8_t alpha = unit_to_byte(linear[i + 3]);
    if (alpha == 0) continue; // no colour to speak of: keep it 0,0,0,0
    // Filter lobes can leave a premultiplied channel above its alpha; linear_to_srgb clamps.
    for (size_t c = 0; c < 3; ++c)
      out.pixels[i + c] = linear_to_srgb(linear[i + c] / linear[i + 3]);
    out.pixels[i + 3] = alpha;
  }
}

} // namespace

int power_of_two_size(int size, int max_size) {
  const int limit = std::max(kMinSize, floor_power_of_two(std::max(max_size, 1)));
  if (size <= kMinSize) return kMinSize;
  const int lower = floor_power_of_two(size);
  if (lower >= limit) return limit;
  // Nearest in log2 terms: above the geometric mean lower*sqrt(2) goes up (exact in integers).
  const int64_t s = size;
  const int nearest = s * s >= 2 * int64_t(lower) * lower ? lower * 2 : lower;
  return std::min(nearest, limit);
}

Image resize_to_power_of_two(const Image& rgba, int max_size) {
  require_rgba8(rgba, "resize_to_power_of_two");
  const int width = power_of_two_size(rgba.width, max_size);
  const int height = power_of_two_size(rgba.height, max_size);
  if (width == rgba.width && height == rgba.height) return rgba;

  const std::vector<float> resized =
      resample_rgba(premultiplied_linear(rgba), rgba.width, rgba.height, width, height);

  Image out = rgba;
  out.width = width;
  out.height = height;
  encode_premultiplied(resized, out);
  return out;
}

} // namespace gb

#include "core/textures/image_compare.h"

#include "core/error.h"
#include "core/textures/palette.h"
#include "core/textures/texture_checks.h"

#include <cmath>
#include <limits>

namespace gb {

Image indexed_to_rgba(const Image& indexed, bool masked) {
  if (indexed.format != PixelFormat::Indexed8)
    fail_in_file(indexed.name, "indexed_to_rgba: expected an indexed image");
  if (indexed.pixels.size() != size_t(indexed.width) * size_t(indexed.height))
    fail_in_file(indexed.name, "indexed_to_rgba: pixel count does not match the size");
  Image out = indexed;
  out.format = PixelFormat::Rgba8;
  out.palette_colors = 0;
  out.pixels.assign(indexed.pixels.size() * 4, 0);
  for (size_t i = 0; i < indexed.pixels.size(); ++i) {
    const int index = indexed.pixels[i];
    if (masked && index == kMaskedIndex) continue;
    for (size_t c = 0; c < 3; ++c) out.pixels[i * 4 + c] = indexed.palette[size_t(index) * 3 + c];
    out.pixels[i * 4 + 3] = 255;
  }
  return out;
}

double psnr_rgb(const Image& reference, const Image& other, uint8_t alpha_threshold) {
  require_rgba8(reference, "psnr");
  require_rgba8(other, "psnr");
  if (reference.width != other.width || reference.height != other.height)
    fail_in_file(other.name, "psnr: size differs from " + reference.name);
  double squared = 0.0;
  size_t samples = 0;
  for (size_t i = 0; i < reference.pixels.size(); i += 4) {
    if (reference.pixels[i + 3] < alpha_threshold) continue;
    for (size_t c = 0; c < 3; ++c) {
      const double d = double(reference.pixels[i + c]) - double(other.pixels[i + c]);
      squared += d * d;
    }
    samples += 3;
  }
  if (samples == 0 || squared == 0.0) return std::numeric_limits<double>::infinity();
  return 10.0 * std::log10(255.0 * 255.0 * double(samples) / squared);
}

} // namespace gb

#include "core/textures/palette.h"

#include "core/textures/palette_steps.h"
#include "core/textures/texture_checks.h"

#include <algorithm>

namespace gb {
namespace palette {

std::vector<uint8_t> opaque_texels(const Image& rgba, uint8_t alpha_threshold) {
  std::vector<uint8_t> opaque(rgba.pixels.size() / 4);
  for (size_t i = 0; i < opaque.size(); ++i) opaque[i] = rgba.pixels[i * 4 + 3] >= alpha_threshold;
  return opaque;
}

Image empty_indexed(const Image& rgba) {
  Image out;
  out.name = rgba.name;
  out.width = rgba.width;
  out.height = rgba.height;
  out.format = PixelFormat::Indexed8;
  out.pixels.assign(rgba.pixels.size() / 4, 0);
  out.palette_colors = 256; // studiomdl and the engine always read 256 entries
  return out;
}

void apply_mask(const std::vector<uint8_t>& opaque, Image& indexed) {
  for (size_t i = 0; i < opaque.size(); ++i)
    if (!opaque[i]) indexed.pixels[i] = uint8_t(kMaskedIndex);
  std::copy(kMaskedColor, kMaskedColor + 3, indexed.palette.begin() + kMaskedIndex * 3);
}

} // namespace palette

PaletteResult quantize_to_palette(const Image& rgba, const PaletteOptions& options) {
  require_rgba8(rgba, "palette");
  const std::vector<uint8_t> opaque = palette::opaque_texels(rgba, options.alpha_threshold);
  const bool masked = std::find(opaque.begin(), opaque.end(), 0) != opaque.end();
  const int max_colors = masked ? 255 : 256;
  if (auto exact = palette::exact_palette(rgba, opaque, masked, max_colors)) return *exact;
  return palette::quantized_palette(rgba, opaque, masked, options);
}

} // namespace gb

// Images that already fit a palette keep their colours bit for bit: quantising them would
// only move colours the artist chose (8-bit BMP sources, flat-colour and pixel-art textures).
#include "core/textures/palette_steps.h"

#include <unordered_map>

namespace gb::palette {

std::optional<PaletteResult> exact_palette(const Image& rgba, const std::vector<uint8_t>& opaque,
                                           bool masked, int max_colors) {
  PaletteResult result{empty_indexed(rgba), masked, 0};
  std::unordered_map<uint32_t, uint8_t> index_of; // 0xRRGGBB -> palette index
  for (size_t i = 0; i < opaque.size(); ++i) {
    if (!opaque[i]) continue;
    const uint8_t* texel = &rgba.pixels[i * 4];
    const uint32_t key = uint32_t(texel[0]) << 16 | uint32_t(texel[1]) << 8 | texel[2];
    auto [it, added] = index_of.try_emplace(key, uint8_t(index_of.size()));
    if (added) {
      if (int(index_of.size()) > max_colors) return std::nullopt;
      std::copy(texel, texel + 3, result.image.palette.begin() + it->second * 3);
    }
    result.image.pixels[i] = it->second;
  }
  result.colors = int(index_of.size()) + (masked ? 1 : 0);
  if (masked) apply_mask(opaque, result.image);
  return result;
}

} // namespace gb::palette

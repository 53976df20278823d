// The two ways quantize_to_palette fills a palette, and what they share.
#pragma once

#include "core/textures/palette.h"

#include <optional>
#include <vector>

namespace gb::palette {

// One byte per texel: 1 where alpha >= threshold.
std::vector<uint8_t> opaque_texels(const Image& rgba, uint8_t alpha_threshold);

// Indexed8 image of rgba's name and size with nothing filled in yet.
Image empty_indexed(const Image& rgba);

// The image with its own colours when the opaque texels hold at most `max_colors` distinct
// RGB values; nullopt otherwise.
std::optional<PaletteResult> exact_palette(const Image& rgba, const std::vector<uint8_t>& opaque,
                                           bool masked, int max_colors);

// libimagequant's palette of the opaque texels (255 colours plus index 255 when masked).
PaletteResult quantized_palette(const Image& rgba, const std::vector<uint8_t>& opaque, bool masked,
                                const PaletteOptions& options);

// Sets index 255 to the masked colour and points every transparent texel at it.
void apply_mask(const std::vector<uint8_t>& opaque, Image& indexed);

} // namespace gb::palette

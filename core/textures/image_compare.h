// Measuring what a texture transform lost: used by the tests and bench/palette.
#pragma once

#include "core/scene.h"

namespace gb {

// Indexed8 -> Rgba8 through the palette; when `masked`, index 255 becomes 0,0,0,0 (the
// engine's masked rule) and every other texel is opaque.
Image indexed_to_rgba(const Image& indexed, bool masked);

// Peak signal-to-noise ratio in dB over the RGB channels of the texels whose alpha in
// `reference` is at least `alpha_threshold`; both Rgba8 of one size. Identical texels (or
// none counted) give +infinity. Throws gb::Error naming `other` when the sizes differ.
double psnr_rgb(const Image& reference, const Image& other, uint8_t alpha_threshold = 128);

} // namespace gb

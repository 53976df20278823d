// Power-of-two texture sizes, resampled in linear light.
//
// Half-Life's software and GL renderers resample textures that are not powers of two
// themselves, in sRGB and without regard for transparency; doing it here, once and well,
// keeps the compiled texture what the artist painted.
#pragma once

#include "core/scene.h"

namespace gb {

// Side length a texture of `size` texels gets: the power of two nearest in log2 terms (ties
// upward), at least 8, at most max_size (itself rounded down to a power of two). The floor
// of 8 wins over a smaller max_size.
int power_of_two_size(int size, int max_size);

// Rgba8 -> Rgba8 of power_of_two_size(width), power_of_two_size(height). Filtered in linear
// light (sRGB decoded, resampled one axis at a time with lanczos3 when shrinking and
// catmull-rom when growing, see resample.h, re-encoded) with premultiplied alpha, so that
// transparent texels lend no colour (no dark fringes). Texels whose alpha rounds to 0 come
// out 0,0,0,0. An image already at its target size is returned unchanged. Throws gb::Error
// naming the image when it is not Rgba8 or its pixel count does not match its size.
Image resize_to_power_of_two(const Image& rgba, int max_size = 512);

} // namespace gb

// sRGB transfer functions (IEC 61966-2-1) between 8-bit texels and linear light.
#pragma once

#include <cstdint>

namespace gb {

// Linear value in [0, 1] of an 8-bit sRGB-encoded channel (exact table lookup).
float srgb_to_linear(uint8_t encoded);
// 8-bit sRGB encoding of a linear value; clamped to [0, 1], rounded to nearest.
uint8_t linear_to_srgb(float linear);
// 8-bit value of a plain [0, 1] quantity such as alpha; clamped (NaN -> 0), rounded to nearest.
uint8_t unit_to_byte(float value);

} // namespace gb

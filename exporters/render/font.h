// A tiny 5x7 bitmap font for the labels of contact sheets: digits, letters (lower case drawn
// as upper case) and the punctuation of model and sequence names; anything else is a '?'.
#pragma once

#include "exporters/render/render.h"

#include <array>
#include <cstdint>
#include <string_view>

namespace gb::render {

constexpr int kGlyphWidth = 5, kGlyphHeight = 7, kGlyphAdvance = 6;

// Draws `text` with its top-left corner at (x, y), clipped to the image and to `max_width`
// pixels (a name too long for its tile is cut).
void draw_text(RgbaImage& image, int x, int y, std::string_view text, int max_width,
               const std::array<uint8_t, 4>& colour);

} // namespace gb::render

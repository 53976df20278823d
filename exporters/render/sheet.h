// A contact sheet: one row per sequence (its first, middle and last frame, labelled with the
// name, frame count and fps), then one tile per skin family and one per bodygroup choice.
#pragma once

#include "exporters/render/render.h"

namespace gb::render {

constexpr int kSheetTile = 160; // pixels per side of one tile

RgbaImage render_sheet(const compiled::Model& model, const View& view, const Style& style);

} // namespace gb::render

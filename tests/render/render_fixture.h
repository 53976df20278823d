// Small QC models made at run time for the render tests: a plate facing the engine's front
// (SMD -Y) with a bodygroup choice (plate or a narrow triangle), two skin families (red,
// blue), and a masked texture whose left half is palette index 255.
#pragma once

#include "exporters/render/render.h"

#include <filesystem>
#include <string>

namespace gb::test {

enum class PlateTexture { Skins, Masked };

// Writes <dir>/plate.qc with its SMDs and BMPs; returns the QC.
std::filesystem::path write_plate_model(const std::filesystem::path& dir, PlateTexture texture);

// The PNG's pixels (RGBA); fails the test when it cannot be read.
render::RgbaImage read_png(const std::filesystem::path& path);

// Pixels that differ from `background` (RGB).
size_t covered_pixels(const render::RgbaImage& image, const std::array<uint8_t, 3>& background);

} // namespace gb::test

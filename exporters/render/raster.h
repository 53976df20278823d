// Triangle rasterizing: fixed-point edge functions (1/16 pixel) with a top-left fill rule, so
// coverage is exact and the same on every machine, and a depth buffer.
#pragma once

#include "exporters/render/render.h"

#include <array>
#include <cstdint>
#include <vector>

namespace gb::render {

struct ScreenCorner {
  int64_t x = 0, y = 0; // 1/16 pixel, y down
  float depth = 0.0f;   // larger is nearer the camera
  float s = 0.0f, t = 0.0f, light = 1.0f;
};

struct ScreenTriangle {
  std::array<ScreenCorner, 3> corners;
  const compiled::Texture* texture = nullptr;
};

// Pixel tests one picture may make: real models test each pixel a few times; a damaged model
// of thousands of picture-sized triangles would take minutes, and is refused instead.
constexpr int64_t kPixelTestBudget = int64_t(1) << 30;

struct Target {
  RgbaImage image;
  std::vector<float> depth; // width * height
  int64_t budget = kPixelTestBudget;
};

// Pixel position in 1/16 pixel.
int64_t to_fixed(float pixels);

// Draws the triangle when it faces the camera (the engine culls back faces). Additive
// textures are depth-tested but do not write depth. Throws gb::Error when the picture's
// pixel-test budget runs out.
void draw_triangle(const ScreenTriangle& triangle, Target& target);

} // namespace gb::render

#include "exporters/render/raster.h"

#include "core/error.h"
#include "core/scene.h"
#include "exporters/render/shading.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace gb::render {

namespace {

constexpr int64_t kSub = 16; // subpixel steps per pixel

int64_t edge(const ScreenCorner& a, const ScreenCorner& b, int64_t px, int64_t py) {
  return (b.x - a.x) * (py - a.y) - (b.y - a.y) * (px - a.x);
}

// With the corners ordered clockwise on screen (positive area, y down), a pixel centre on a
// top or left edge belongs to the triangle and one on another edge does not, so that a
// shared edge is drawn once.
int64_t fill_bias(const ScreenCorner& a, const ScreenCorner& b) {
  const int64_t dx = b.x - a.x, dy = b.y - a.y;
  return (dy < 0 || (dy == 0 && dx > 0)) ? 0 : -1;
}

} // namespace

// Far outside the picture a corner's exact place does not matter, but the edge functions
// products must stay inside 64 bits: positions are clamped to +-2^23 pixels (NaN to 0).
int64_t to_fixed(float pixels) {
  constexpr double kFar = double(1 << 23);
  const double clamped = pixels == pixels ? std::clamp(double(pixels), -kFar, kFar) : 0.0;
  return int64_t(std::llround(clamped * double(kSub)));
}

void draw_triangle(const ScreenTriangle& triangle, Target& target) {
  ScreenCorner v0 = triangle.corners[0], v1 = triangle.corners[1], v2 = triangle.corners[2];
  // Counter-clockwise in model space is counter-clockwise on screen, which with y down has a
  // negative area; back faces (positive or zero) are culled. Swapping two corners makes the
  // edge functions positive inside.
  const int64_t area = -edge(v0, v1, v2.x, v2.y);
  if (area <= 0) return;
  std::swap(v1, v2);
  const int width = target.image.width, height = target.image.height;
  const int64_t x0 = std::max<int64_t>(0, std::min({v0.x, v1.x, v2.x}) / kSub - 1);
  const int64_t x1 = std::min<int64_t>(width - 1, std::max({v0.x, v1.x, v2.x}) / kSub + 1);
  const int64_t y0 = std::max<int64_t>(0, std::min({v0.y, v1.y, v2.y}) / kSub - 1);
  const int64_t y1 = std::min<int64_t>(height - 1, std::max({v0.y, v1.y, v2.y}) / kSub + 1);
  if (x1 < x0 || y1 < y0) return;
  target.budget -= (x1 - x0 + 1) * (y1 - y0 + 1);
  if (target.budget < 0)
    fail_in_file("picture", "more than " + std::to_string(kPixelTestBudget) +
                                " pixel tests: the model's triangles overlap the picture too many "
                                "times to draw");
  const int64_t b0 = fill_bias(v1, v2), b1 = fill_bias(v2, v0), b2 = fill_bias(v0, v1);
  const bool additive = triangle.texture && (triangle.texture->flags & kAdditive);
  const double inv_area = 1.0 / double(area);
  for (int64_t y = y0; y <= y1; ++y) {
    const int64_t py = y * kSub + kSub / 2;
    for (int64_t x = x0; x <= x1; ++x) {
      const int64_t px = x * kSub + kSub / 2;
      const int64_t w0 = edge(v1, v2, px, py), w1 = edge(v2, v0, px, py), w2 = edge(v0, v1, px, py);
      if (w0 + b0 < 0 || w1 + b1 < 0 || w2 + b2 < 0) continue;
      // Orthographic: screen-affine interpolation is exact for depth and texels.
      const double l0 = double(w0) * inv_area, l1 = double(w1) * inv_area,
                   l2 = double(w2) * inv_area;
      auto lerp = [&](float a, float b, float c) {
        return float(l0 * double(a) + l1 * double(b) + l2 * double(c));
      };
      const size_t at = size_t(y) * size_t(width) + size_t(x);
      const float depth = lerp(v0.depth, v1.depth, v2.depth);
      if (depth <= target.depth[at]) continue;
      uint8_t* rgba = target.image.pixels.data() + at * 4;
      if (!shade_pixel(triangle.texture, lerp(v0.s, v1.s, v2.s), lerp(v0.t, v1.t, v2.t),
                       lerp(v0.light, v1.light, v2.light), rgba))
        continue;
      if (!additive) target.depth[at] = depth;
    }
  }
}

} // namespace gb::render

// Strip/fan generation: every input triangle comes back exactly once with its winding, under
// the engine's decoding (mdl-v10.md §12.4), and no command exceeds 127 corners.
#include "exporters/mdl/geometry_steps.h"
#include "formats/mdl/mdl_layout.h"
#include "formats/mdl/triangle_commands.h"

#include <algorithm>
#include <gtest/gtest.h>
#include <random>

namespace gb {
namespace {

using compile::Corner;
using compile::StoredTriangle;

Corner c(int v) {
  return Corner{int16_t(v), int16_t(v % 7), int16_t(v % 5), int16_t(v % 3)};
}

// The smallest rotation of the triangle's vertex indices (keeps the winding).
std::array<int, 3> canonical(const StoredTriangle& t) {
  std::array<int, 3> best{t[0].vertex, t[1].vertex, t[2].vertex};
  for (size_t r = 1; r < 3; ++r)
    best = std::min(best, {t[r].vertex, t[(r + 1) % 3].vertex, t[(r + 2) % 3].vertex});
  return best;
}

void expect_round_trip(const std::vector<StoredTriangle>& input) {
  const auto commands = compile::build_strips(input);
  for (const auto& cmd : commands) {
    EXPECT_GE(cmd.corners.size(), 3u);
    EXPECT_LE(cmd.corners.size(), size_t(mdl::kMaxStripLength));
  }
  compiled::Mesh mesh;
  mesh.commands = commands;
  auto out = mdl::mesh_triangles(mesh);
  ASSERT_EQ(out.size(), input.size());
  std::vector<std::array<int, 3>> want, got;
  for (const auto& t : input) want.push_back(canonical(t));
  for (const auto& t : out) {
    got.push_back(canonical(t));
    // Full corner records survive too, not only vertex indices.
    for (const Corner& k : t) EXPECT_TRUE(compile::same_corner(k, c(k.vertex)));
  }
  std::sort(want.begin(), want.end());
  std::sort(got.begin(), got.end());
  EXPECT_EQ(want, got);
}

std::vector<StoredTriangle> grid(int n) {
  std::vector<StoredTriangle> tris;
  auto at = [n](int x, int y) { return c(y * (n + 1) + x); };
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      tris.push_back({at(x, y), at(x + 1, y), at(x + 1, y + 1)});
      tris.push_back({at(x, y), at(x + 1, y + 1), at(x, y + 1)});
    }
  return tris;
}

TEST(Strips, SingleTriangle) {
  expect_round_trip({{c(0), c(1), c(2)}});
}

TEST(Strips, QuadBecomesOneCommand) {
  const std::vector<StoredTriangle> quad{{c(0), c(1), c(2)}, {c(0), c(2), c(3)}};
  EXPECT_EQ(compile::build_strips(quad).size(), 1u);
  expect_round_trip(quad);
}

TEST(Strips, FanAroundACentre) {
  std::vector<StoredTriangle> fan;
  for (int i = 1; i <= 8; ++i) fan.push_back({c(0), c(i), c(i % 8 + 1)});
  expect_round_trip(fan);
  EXPECT_LE(compile::build_strips(fan).size(), 2u);
}

TEST(Strips, LargeGridStaysUnder127CornersPerCommand) {
  const auto tris = grid(40); // 3200 triangles
  expect_round_trip(tris);
  EXPECT_LT(compile::build_strips(tris).size(), tris.size() / 4);
}

TEST(Strips, RandomSoupWithSharedAndDegenerateCorners) {
  std::mt19937 rng(12345);
  std::uniform_int_distribution<int> pick(0, 40);
  std::vector<StoredTriangle> tris;
  for (int i = 0; i < 500; ++i) tris.push_back({c(pick(rng)), c(pick(rng)), c(pick(rng))});
  expect_round_trip(tris);
}

TEST(Strips, NonManifoldEdgesAreStillCovered) {
  // Three triangles share the edge 0-1 in the same and opposite directions.
  expect_round_trip(
      {{c(0), c(1), c(2)}, {c(1), c(0), c(3)}, {c(1), c(0), c(4)}, {c(0), c(1), c(5)}});
}

} // namespace
} // namespace gb

// simplify_mesh (core/to_goldsrc/simplify.h): meshoptimizer only removes vertices, so every kept
// corner is a source corner with its skin weights; open borders and UV seams stay.
#include "core/to_goldsrc/simplify.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <tuple>

namespace gb {
namespace {

// A gently curved open sheet of n x n quads, weights blending two bones along x, and a UV seam
// down the middle (the two halves have their own texture coordinates there).
Mesh sheet(int n) {
  Mesh mesh;
  mesh.name = "sheet";
  auto at = [&](int x, int y, bool right) {
    Vertex v;
    const float fx = float(x) / float(n), fy = float(y) / float(n);
    v.position = {fx * 20.0f, fy * 20.0f, 2.0f * std::sin(fx * 3.0f) * std::cos(fy * 2.0f)};
    v.normal = {0, 0, 1};
    v.uv = {right ? 0.5f + fx : fx, fy};
    v.weights = {{0, 1.0f - fx}, {1, fx}};
    return v;
  };
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      const bool right = x >= n / 2;
      mesh.triangles.push_back(
          {0, {at(x, y, right), at(x + 1, y, right), at(x + 1, y + 1, right)}});
      mesh.triangles.push_back(
          {0, {at(x, y, right), at(x + 1, y + 1, right), at(x, y + 1, right)}});
    }
  return mesh;
}

using Key = std::tuple<float, float, float, float, float>;
Key key(const Vertex& v) {
  return {v.position.x, v.position.y, v.position.z, v.uv.x, v.uv.y};
}

TEST(Simplify, KeptCornersAreSourceCornersWithTheirWeightsAndBordersStay) {
  Mesh mesh = sheet(60); // 7200 triangles
  const Mesh source = mesh;
  std::vector<Vertex> corners;
  std::set<Key> border, seam;
  for (const Triangle& t : source.triangles)
    for (const Vertex& v : t.corners) {
      corners.push_back(v);
      if (v.position.x == 0.0f || v.position.y == 0.0f || v.position.x == 20.0f ||
          v.position.y == 20.0f)
        border.insert(key(v));
      if (v.position.x == 10.0f) seam.insert(key(v));
    }
  const SimplifyResult r = simplify_mesh(mesh, 700);
  EXPECT_EQ(r.triangles_before, 7200u);
  EXPECT_EQ(r.triangles_after, mesh.triangles.size());
  EXPECT_LE(mesh.triangles.size(), 700u);
  EXPECT_GT(r.error, 0.0f);
  std::set<Key> kept;
  for (const Triangle& t : mesh.triangles)
    for (const Vertex& v : t.corners) {
      kept.insert(key(v));
      EXPECT_NE(std::find(corners.begin(), corners.end(), v), corners.end())
          << "a corner that is no source corner (weights or attributes lost)";
    }
  for (const Key& k : border) EXPECT_TRUE(kept.count(k)) << "a border vertex moved away";
  // Both sides of the seam keep a vertex wherever one of them does: the seam is not torn.
  for (const Key& k : seam)
    if (kept.count(k)) {
      const bool right = std::get<3>(k) > 0.75f; // u is 1 on the right half, 0.5 on the left
      Key twin = k;
      std::get<3>(twin) = right ? std::get<3>(k) - 0.5f : std::get<3>(k) + 0.5f;
      EXPECT_TRUE(kept.count(twin)) << "seam torn at y = " << std::get<1>(k);
    }
}

TEST(Simplify, ABudgetAboveTheModelChangesNothing) {
  Scene scene;
  scene.meshes = {sheet(10)};
  const Scene before = scene;
  std::vector<std::string> report;
  simplify_to_budget(scene, 200, &report);
  EXPECT_TRUE(scene == before);
  EXPECT_TRUE(report.empty());
  simplify_to_budget(scene, 100, &report);
  EXPECT_LE(scene.meshes[0].triangles.size(), 100u);
  ASSERT_EQ(report.size(), 1u);
  EXPECT_NE(report[0].find("simplified from 200 to"), std::string::npos) << report[0];
  EXPECT_EQ(default_max_triangles(kGoldsrcLimits), 21824u);
  EXPECT_EQ(default_max_triangles(kXashLimits), 174752u);
}

} // namespace
} // namespace gb

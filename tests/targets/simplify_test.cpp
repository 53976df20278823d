// --max-triangles (core/to_goldsrc/simplify.h): a capsule of 39,800 triangles on two bones,
// written at run time, converts into a model within the budget that keeps the source's shape.
//
// Tolerances. The source is a 100 x 200 tessellation of a capsule of radius 10: its own facets
// lie up to R (1 - cos(pi / 100)) = 0.005 units inside the exact surface. 4000 triangles over
// the same area (about 2 x 2 units each) can hold the curvature of radius 10 only to a sagitta of
// about L^2 / 8R = 0.05 units for an edge of L = 2, on the bounding box too: its extremes are
// vertices of the source, kept or removed, never moved. So the posed bounding box from the front
// and the side must stay within 0.1 units (1% of the radius) of the source's, and the mean
// distance of the simplified surface to the exact one within 0.05 units, where a careless
// simplification (a pole collapsed, a seam torn open) is off by whole units.
#include "cli/load_scene.h"
#include "tests/support/test_support.h"
#include "tests/targets/capsule_smd.h"

#include <gtest/gtest.h>

#include <cmath>

namespace gb {
namespace {

namespace fs = std::filesystem;
using test::quoted;

struct Box {
  glm::vec3 min{1e30f}, max{-1e30f};
  void add(const glm::vec3& p) {
    min = glm::min(min, p);
    max = glm::max(max, p);
  }
};

Box posed_box(const Scene& scene) {
  Box box;
  for (const Mesh& mesh : scene.meshes)
    for (const Triangle& t : mesh.triangles)
      for (const Vertex& v : t.corners) box.add(v.position);
  return box;
}

size_t triangle_count(const Scene& scene) {
  size_t n = 0;
  for (const Mesh& mesh : scene.meshes) n += mesh.triangles.size();
  return n;
}

// Area-weighted mean distance to the exact capsule over points spread on every triangle
// (corners, edge midpoints, centroid).
double mean_surface_distance(const Scene& scene, const test::Capsule& capsule) {
  double sum = 0, area = 0;
  for (const Mesh& mesh : scene.meshes)
    for (const Triangle& t : mesh.triangles) {
      const glm::vec3 a = t.corners[0].position, b = t.corners[1].position,
                      c = t.corners[2].position;
      const double w = 0.5 * glm::length(glm::cross(b - a, c - a));
      const glm::vec3 points[] = {
          a, b, c, (a + b) * 0.5f, (b + c) * 0.5f, (c + a) * 0.5f, (a + b + c) / 3.0f};
      double d = 0;
      for (const glm::vec3& p : points) d += test::capsule_distance(capsule, p);
      sum += w * d / 7.0;
      area += w;
    }
  return area > 0 ? sum / area : 1e30;
}

TEST(Simplify, AFortyThousandTriangleCapsuleFitsFourThousandAndKeepsItsShape) {
  const fs::path dir = test::scratch_dir("simplify_capsule");
  const test::Capsule capsule;
  const int source_triangles = test::write_capsule_smd(dir / "capsule.smd", capsule);
  ASSERT_EQ(source_triangles, 39800);
  const test::RunResult run =
      test::run_cli("convert " + quoted((dir / "capsule.smd").string()) + " " +
                    quoted((dir / "capsule.mdl").string()) + " --max-triangles 4000");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("simplified from 39800 to"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("meshoptimizer error"), std::string::npos) << run.output;

  const Scene source = cli::load_scene(dir / "capsule.smd");
  const Scene model = cli::load_scene(dir / "capsule.mdl");
  EXPECT_LE(triangle_count(model), 4000u);
  EXPECT_GE(triangle_count(model), 3000u) << "simplified far below the budget";
  const Box from = posed_box(source), to = posed_box(model);
  for (int axis = 0; axis < 3; ++axis) { // x and z: the side view; y and z: the front view
    EXPECT_NEAR(to.min[axis], from.min[axis], 0.1f) << "axis " << axis;
    EXPECT_NEAR(to.max[axis], from.max[axis], 0.1f) << "axis " << axis;
  }
  const double source_distance = mean_surface_distance(source, capsule);
  const double model_distance = mean_surface_distance(model, capsule);
  EXPECT_LT(source_distance, 0.01) << "the fixture is not the capsule it should be";
  EXPECT_LT(model_distance, 0.05);
  std::printf("capsule: %zu -> %zu triangles, mean distance to the surface %.4f -> %.4f units, "
              "box (%.3f %.3f %.3f)-(%.3f %.3f %.3f) -> (%.3f %.3f %.3f)-(%.3f %.3f %.3f)\n",
              triangle_count(source), triangle_count(model), source_distance, model_distance,
              from.min.x, from.min.y, from.min.z, from.max.x, from.max.y, from.max.z, to.min.x,
              to.min.y, to.min.z, to.max.x, to.max.y, to.max.z);
}

} // namespace
} // namespace gb

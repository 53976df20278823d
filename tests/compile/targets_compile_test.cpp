// The compiler checks the target's limits (CompileOptions::limits): a submodel of 2601 vertices
// is refused for GoldSrc and stored whole for Xash3D; core's body parts always pass the check.
#include "core/error.h"
#include "core/to_goldsrc/body_parts.h"
#include "exporters/mdl/mdl_compiler.h"
#include "tests/compile/cube_scene.h"

#include <gtest/gtest.h>

namespace gb {
namespace {

// cube_scene with its mesh replaced by a flat grid of n x n quads on bone 0: (n + 1)^2 vertices.
Scene grid_scene(int n) {
  Scene scene = test::cube_scene();
  Mesh& mesh = scene.meshes[0];
  mesh.triangles.clear();
  auto at = [&](int x, int y) {
    return test::corner({float(x), float(y), 0.0f}, {0.0f, 0.0f, 1.0f},
                        {float(x) / float(n), float(y) / float(n)});
  };
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      mesh.triangles.push_back({0, {at(x, y), at(x + 1, y), at(x + 1, y + 1)}});
      mesh.triangles.push_back({0, {at(x, y), at(x + 1, y + 1), at(x, y + 1)}});
    }
  return scene;
}

TEST(CompileTargets, XashStoresASubmodelOverGoldsrcsVertexLimit) {
  const Scene scene = grid_scene(50);
  CompileOptions goldsrc;
  try {
    compile_model(scene, goldsrc);
    FAIL() << "2601 vertices accepted for goldsrc";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("2601 unique vertices"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("2048"), std::string::npos) << e.what();
  }
  CompileOptions xash;
  xash.limits = kXashLimits;
  const compiled::Model model = compile_model(scene, xash);
  ASSERT_EQ(model.body_parts.size(), 1u);
  EXPECT_EQ(model.body_parts[0].models[0].vertices.size(), 2601u);
}

TEST(CompileTargets, BodyPartsCoreFitsPassTheCompilersCount) {
  Scene scene = grid_scene(50);
  scene.game.body_parts.clear();
  build_body_parts(scene, kGoldsrcLimits, "grid.obj", nullptr);
  ASSERT_EQ(scene.game.body_parts.size(), 2u);
  const compiled::Model model = compile_model(scene, CompileOptions{});
  size_t vertices = 0;
  for (const compiled::BodyPart& part : model.body_parts) {
    const compiled::SubModel& sub = part.models[0];
    EXPECT_LE(sub.vertices.size(), 2048u);
    EXPECT_LE(sub.normals.size(), 2048u);
    vertices += sub.vertices.size();
  }
  EXPECT_GE(vertices, 2601u); // pieces share their cut edges
}

} // namespace
} // namespace gb

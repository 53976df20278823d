// Meshes -> body parts: merged when they share a bind pose, split at the submodel limits.
#include "core/error.h"
#include "core/to_goldsrc/body_parts.h"

#include <gtest/gtest.h>

#include <set>
#include <tuple>

namespace gb {
namespace {

// A strip of `quads` separate quads (4 unique vertices, 2 triangles each) bound to `bone`.
Mesh quads_mesh(const std::string& name, int quads, int bone, std::vector<BonePose> bind) {
  Mesh mesh;
  mesh.name = name;
  mesh.bind_pose = std::move(bind);
  for (int q = 0; q < quads; ++q) {
    Vertex v[4];
    for (int k = 0; k < 4; ++k) {
      v[k].position = {float(q) * 3.0f + float(k & 1), float(k >> 1), 0.0f};
      v[k].normal = {0, 0, 1};
      v[k].bone = bone;
    }
    mesh.triangles.push_back({0, {v[0], v[1], v[3]}});
    mesh.triangles.push_back({0, {v[0], v[3], v[2]}});
  }
  return mesh;
}

size_t unique_positions(const Mesh& mesh) {
  std::set<std::tuple<int, float, float, float>> seen;
  for (const Triangle& t : mesh.triangles)
    for (const Vertex& v : t.corners)
      seen.insert({v.bone, v.position.x, v.position.y, v.position.z});
  return seen.size();
}

Scene scene_with_bones() {
  Scene scene;
  scene.bones = {{"root", -1, {}}, {"b", 0, {{0, 0, 5}, {}}}};
  return scene;
}

TEST(BodyParts, MeshesSharingABindPoseBecomeOneSubmodel) {
  Scene scene = scene_with_bones();
  const std::vector<BonePose> bind{scene.bones[0].rest, scene.bones[1].rest};
  scene.meshes = {quads_mesh("Body Mesh", 10, 0, bind), quads_mesh("hat", 5, 1, bind)};
  std::vector<std::string> report;
  build_body_parts(scene, kGoldsrcLimits, "x.glb", &report);
  ASSERT_EQ(scene.meshes.size(), 1u);
  EXPECT_EQ(scene.meshes[0].triangles.size(), 30u);
  ASSERT_EQ(scene.game.body_parts.size(), 1u);
  EXPECT_EQ(scene.game.body_parts[0].models[0].name, "Body_Mesh");
  EXPECT_EQ(scene.game.body_parts[0].models[0].mesh, 0);
  EXPECT_EQ(report.size(), 1u);
}

TEST(BodyParts, DifferentBindPosesGetTheirOwnBodyPart) {
  Scene scene = scene_with_bones();
  std::vector<BonePose> other{scene.bones[0].rest, {{0, 0, 7}, {}}};
  scene.meshes = {quads_mesh("a", 2, 0, {scene.bones[0].rest, scene.bones[1].rest}),
                  quads_mesh("a", 2, 1, other)};
  build_body_parts(scene, kGoldsrcLimits, "x.glb", nullptr);
  ASSERT_EQ(scene.game.body_parts.size(), 2u);
  EXPECT_EQ(scene.game.body_parts[1].name, "body2");
  EXPECT_EQ(scene.game.body_parts[1].models[0].name, "a_2") << "SMD names must not collide";
}

TEST(BodyParts, SplitsAtTheVertexLimitAndKeepsEveryTriangle) {
  Scene scene = scene_with_bones();
  scene.meshes = {quads_mesh("big", 1500, 0, {scene.bones[0].rest, scene.bones[1].rest})};
  std::vector<std::string> report;
  build_body_parts(scene, kGoldsrcLimits, "x.glb", &report);
  ASSERT_EQ(scene.meshes.size(), 3u); // 6000 unique vertices, 2048 per submodel
  size_t triangles = 0;
  for (const Mesh& mesh : scene.meshes) {
    EXPECT_LE(unique_positions(mesh), 2048u);
    triangles += mesh.triangles.size();
  }
  EXPECT_EQ(triangles, 3000u);
  EXPECT_EQ(scene.game.body_parts.size(), 3u);
  EXPECT_EQ(scene.meshes[1].name, "big_part2");
  ASSERT_FALSE(report.empty());
  EXPECT_NE(report.back().find("split into 3 body parts"), std::string::npos);
}

TEST(BodyParts, TooManyBodyPartsIsAClearError) {
  Scene scene = scene_with_bones();
  scene.meshes = {quads_mesh("big", 1500, 0, {scene.bones[0].rest, scene.bones[1].rest})};
  EngineLimits limits = kGoldsrcLimits;
  limits.body_parts = 2;
  try {
    build_body_parts(scene, limits, "big.glb", nullptr);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("big.glb"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("3 body parts"), std::string::npos);
  }
}

TEST(BodyParts, ExistingBodyPartsAreKept) {
  Scene scene = scene_with_bones();
  scene.meshes = {quads_mesh("a", 1, 0, {})};
  scene.game.body_parts = {{"studio", {{"a", 0}}}};
  build_body_parts(scene, kGoldsrcLimits, "x.qc", nullptr);
  EXPECT_EQ(scene.game.body_parts[0].name, "studio");
}

} // namespace
} // namespace gb

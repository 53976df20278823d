// Unused bones dropped and the skeleton merged down to the limit without moving what stays.
#include "core/math.h"
#include "core/to_goldsrc/bone_limit.h"
#include "core/to_goldsrc/bone_merge.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

namespace gb {
namespace {

// A chain root -> b1 -> ... -> b(n-1), each 2 units up and turned a little; one vertex on
// each bone at `vertex_every`, and an animation that bends every joint.
Scene chain(int bones, int vertex_every) {
  Scene scene;
  for (int b = 0; b < bones; ++b)
    scene.bones.push_back(
        {"b" + std::to_string(b), b - 1, {{0, 0, b ? 2.0f : 0.0f}, {0.05f, 0, 0}}});
  Mesh mesh;
  for (const Bone& bone : scene.bones) mesh.bind_pose.push_back(bone.rest);
  const std::vector<glm::mat4> bind = rest_world_matrices(scene.bones);
  for (int b = 0; b < bones; b += vertex_every) {
    Triangle t;
    for (int k = 0; k < 3; ++k) {
      t.corners[size_t(k)].position = glm::vec3(bind[size_t(b)] * glm::vec4(float(k), 1, 0, 1));
      t.corners[size_t(k)].bone = b;
    }
    mesh.triangles.push_back(t);
  }
  scene.meshes = {mesh};
  Animation a;
  a.name = "bend";
  a.bone_count = bones;
  a.bone_present.assign(size_t(bones), 1);
  for (int f = 0; f < 4; ++f)
    for (const Bone& bone : scene.bones)
      a.poses.push_back({bone.rest.position, {0.05f + 0.1f * float(f), 0.02f * float(f), 0}});
  scene.animations = {a};
  return scene;
}

// World positions of every vertex at frame f of animation 0.
std::vector<glm::vec3> posed(const Scene& scene, int f) {
  std::vector<BonePose> pose;
  for (int b = 0; b < int(scene.bones.size()); ++b) pose.push_back(scene.animations[0].pose(f, b));
  const std::vector<glm::mat4> world = world_matrices(scene.bones, pose);
  const std::vector<glm::mat4> bind = world_matrices(scene.bones, scene.meshes[0].bind_pose);
  std::vector<glm::vec3> out;
  for (const Triangle& t : scene.meshes[0].triangles)
    for (const Vertex& v : t.corners)
      out.push_back(glm::vec3(world[size_t(v.bone)] * glm::inverse(bind[size_t(v.bone)]) *
                              glm::vec4(v.position, 1.0f)));
  return out;
}

TEST(BoneLimit, UnusedBonesDroppedEverythingElseStays) {
  Scene scene = chain(10, 3); // vertices on b0, b3, b6, b9: b10.. none; b7, b8 needed by b9
  scene.bones.push_back({"loose", 4, {}});
  for (Mesh& m : scene.meshes) m.bind_pose.push_back({});
  Animation& a = scene.animations[0];
  std::vector<BonePose> poses;
  for (int f = 0; f < a.frame_count(); ++f) {
    for (int b = 0; b < a.bone_count; ++b) poses.push_back(a.pose(f, b));
    poses.push_back({});
  }
  a.poses = poses;
  a.bone_count = 11;
  a.bone_present.push_back(1);
  scene.game.attachments = {{"muzzle", "B4", {1, 0, 0}}};
  const std::vector<glm::vec3> before = posed(scene, 3);
  std::vector<std::string> report;
  drop_unused_bones(scene, &report);
  ASSERT_EQ(scene.bones.size(), 10u) << "only 'loose' goes: b4 carries an attachment";
  ASSERT_EQ(report.size(), 1u);
  EXPECT_NE(report[0].find("loose"), std::string::npos);
  const std::vector<glm::vec3> after = posed(scene, 3);
  for (size_t i = 0; i < before.size(); ++i) EXPECT_LT(glm::distance(before[i], after[i]), 1e-4f);
}

TEST(BoneLimit, MergeKeepsChildrenInPlace) {
  Scene scene = chain(6, 1);
  // Move b2's vertex onto b3 first, so merging b2 changes nothing that is drawn.
  for (Vertex& v : scene.meshes[0].triangles[2].corners) v.bone = 3;
  std::vector<glm::vec3> before = posed(scene, 2);
  merge_bone_into_parent(scene, 2, nullptr);
  ASSERT_EQ(scene.bones.size(), 5u);
  EXPECT_EQ(scene.bones[2].name, "b3");
  EXPECT_EQ(scene.bones[2].parent, 1);
  std::vector<glm::vec3> after = posed(scene, 2);
  for (size_t i = 0; i < before.size(); ++i) EXPECT_LT(glm::distance(before[i], after[i]), 1e-4f);
}

TEST(BoneLimit, MergesTheCheapestBonesUntilTheSkeletonFits) {
  Scene scene = chain(140, 1);
  std::vector<std::string> report;
  merge_bones_to_limit(scene, 127, "rig.glb", &report);
  EXPECT_EQ(scene.bones.size(), 127u);
  EXPECT_EQ(report.size(), 13u);
  for (const std::string& line : report) EXPECT_NE(line.find("mean error"), std::string::npos);
  for (size_t b = 1; b < scene.bones.size(); ++b) EXPECT_LT(scene.bones[b].parent, int(b));
  for (const Triangle& t : scene.meshes[0].triangles)
    for (const Vertex& v : t.corners) EXPECT_LT(v.bone, 127);
  EXPECT_EQ(scene.animations[0].bone_count, 127);
  EXPECT_EQ(scene.animations[0].poses.size(), 4u * 127u);
}

TEST(BoneLimit, CostIsZeroForABoneThatMovesLikeItsParent) {
  Scene scene = chain(3, 1);
  for (int f = 0; f < 4; ++f) scene.animations[0].pose(f, 2).rotation = {0, 0, 0};
  scene.bones[2].rest.rotation = {0, 0, 0};
  scene.meshes[0].bind_pose[2].rotation = {0, 0, 0};
  const std::vector<MergeCost> costs = bone_merge_costs(scene);
  EXPECT_GT(costs[1].total, 0.0);
  EXPECT_EQ(costs[0].total, 0.0);
  // b2 is only translated from b1 and never turns relative to it: merging moves nothing.
  EXPECT_LT(costs[2].max, 1e-4);
}

TEST(BoneLimit, RootsAloneOverTheLimitIsAClearError) {
  Scene scene;
  for (int b = 0; b < 5; ++b) scene.bones.push_back({"r" + std::to_string(b), -1, {}});
  try {
    merge_bones_to_limit(scene, 3, "roots.fbx", nullptr);
    FAIL();
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("roots.fbx"), std::string::npos);
  }
}

} // namespace
} // namespace gb

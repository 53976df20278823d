// rebind_rigidly on scenes shaped unlike the plain bend: influences beyond two, rigid corners,
// several meshes with shared and with different bind poses.
#include "core/rigging/rigid_rebind.h"
#include "tests/rigging/rig_test_scenes.h"

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

namespace gb::test {
namespace {

// The bend with a third bone "twin" moving exactly like "lower", and the joint ring's weights
// split 0.4 upper / 0.3 lower / 0.3 twin: the heaviest single weight is "upper", but the skin
// follows lower+twin (0.6), so the least-error bone is "lower".
Scene bend_with_twin() {
  Scene scene = make_bend_scene();
  scene.bones.push_back(Bone{"twin", 0, scene.bones[1].rest, false});
  scene.meshes[0].bind_pose.push_back(scene.bones[2].rest);
  Animation& bend = scene.animations[0];
  std::vector<BonePose> poses;
  for (int f = 0; f < bend.frame_count(); ++f) {
    poses.push_back(bend.pose(f, 0));
    poses.push_back(bend.pose(f, 1));
    poses.push_back(bend.pose(f, 1));
  }
  bend.poses = poses;
  bend.bone_count = 3;
  bend.bone_present = {1, 1, 1};
  for (Triangle& t : scene.meshes[0].triangles)
    for (Vertex& v : t.corners)
      if (v.position.z == 10.0f) v.weights = {{0, 0.4f}, {1, 0.3f}, {2, 0.3f}};
  return scene;
}

TEST(RiggingScenes, MinErrorFollowsWhereTheSkinGoes) {
  Scene max_weight = bend_with_twin(), min_error = bend_with_twin();
  const RebindReport heaviest = rebind_rigidly(max_weight, {.method = RebindMethod::MaxWeight});
  const RebindReport least = rebind_rigidly(min_error, {.method = RebindMethod::MinError});
  EXPECT_LT(least.result.mean, heaviest.result.mean);
  for (size_t t = 0; t < min_error.meshes[0].triangles.size(); ++t)
    for (size_t c = 0; c < 3; ++c) {
      const Vertex& v = min_error.meshes[0].triangles[t].corners[c];
      if (v.position.z != 10.0f) continue;
      EXPECT_EQ(max_weight.meshes[0].triangles[t].corners[c].bone, 0);
      if (std::abs(v.position.y) < 1e-3f) continue; // on the joint's axis: nothing moves
      EXPECT_EQ(v.bone, 1);                         // "lower" and "twin" tie: the lower index
    }
}

TEST(RiggingScenes, RigidCornersKeepTheirBone) {
  Scene scene = make_bend_scene();
  Triangle prop = scene.meshes[0].triangles[0];
  for (Vertex& v : prop.corners) {
    v.weights.clear();
    v.bone = 1;
  }
  scene.meshes[0].triangles.push_back(prop);
  rebind_rigidly(scene, {});
  for (const Vertex& v : scene.meshes[0].triangles.back().corners) EXPECT_EQ(v.bone, 1);
}

TEST(RiggingScenes, MeshesSharingABindPoseShareHelpers) {
  Scene one = make_bend_scene(), two = make_bend_scene();
  two.meshes.push_back(two.meshes[0]);
  two.meshes[1].name = "tube_copy";
  const RebindReport single = rebind_rigidly(one, {});
  const RebindReport shared = rebind_rigidly(two, {});
  EXPECT_EQ(shared.helper_bones, single.helper_bones);
  EXPECT_EQ(two.meshes[0].triangles, two.meshes[1].triangles);
}

// A second tube authored with "lower" bent 45 degrees: its own bind space, its own helpers,
// and neither mesh moves at its own bind pose.
TEST(RiggingScenes, EachBindPoseGetsItsOwnHelpers) {
  Scene scene = make_bend_scene();
  Mesh bent = scene.meshes[0];
  bent.name = "bent_tube";
  bent.bind_pose[1].rotation = glm::vec3(0.785398f, 0.0f, 0.0f);
  scene.meshes.push_back(bent);
  Scene single = make_bend_scene();
  const RebindReport one = rebind_rigidly(single, {});
  const int bind_first = add_bind_pose_animation(scene, 0);
  const int bind_second = add_bind_pose_animation(scene, 1);
  const RebindReport report = rebind_rigidly(scene, {});
  EXPECT_GT(report.helper_bones, one.helper_bones);
  EXPECT_EQ(scene.meshes[0].bind_pose.size(), scene.bones.size());
  EXPECT_EQ(scene.meshes[1].bind_pose.size(), scene.bones.size());
  EXPECT_LT(max_rigid_displacement(scene, bind_first, 0), 0.01f);
  EXPECT_LT(max_rigid_displacement(scene, bind_second, 1), 0.01f);
  // No corner of one mesh is bound to a helper made for the other's bind pose.
  std::vector<int> first_helpers, second_helpers;
  for (size_t m = 0; m < 2; ++m)
    for (const Triangle& t : scene.meshes[m].triangles)
      for (const Vertex& v : t.corners)
        if (scene.bones[size_t(v.bone)].helper)
          (m ? second_helpers : first_helpers).push_back(v.bone);
  ASSERT_FALSE(first_helpers.empty());
  ASSERT_FALSE(second_helpers.empty());
  for (int h : first_helpers)
    EXPECT_EQ(std::count(second_helpers.begin(), second_helpers.end(), h), 0);
}

} // namespace
} // namespace gb::test

// rigid_binding_error: distances against linear blend skinning, worked out by hand.
#include "core/error.h"
#include "core/rigging/skinning.h"
#include "tests/rigging/rig_test_scenes.h"

#include <cmath>

#include <gtest/gtest.h>

namespace gb::test {
namespace {

Vertex split_vertex(glm::vec3 position, int bone) {
  Vertex v;
  v.position = position;
  v.bone = bone;
  v.weights = {{0, 0.5f}, {1, 0.5f}};
  return v;
}

// Two bones (joint at z = 10), one frame turning the lower bone 90 degrees about X, and one
// triangle at the joint, split 50/50 and bound to the upper bone.
Scene joint_triangle() {
  Scene scene = make_bend_scene({.frames = 2});
  scene.animations[0].poses.erase(scene.animations[0].poses.begin(),
                                  scene.animations[0].poses.begin() + 2); // keep the 90 degrees
  scene.meshes[0].triangles = {Triangle{
      0, {split_vertex({0, 1, 10}, 0), split_vertex({0, -1, 10}, 0), split_vertex({1, 0, 10}, 0)}}};
  return scene;
}

TEST(RiggingSkinningError, MatchesHandWorkedBend) {
  const Scene scene = joint_triangle();
  // At 90 degrees the lower bone takes (0, 1, 10) to (0, 0, 11), the blend is (0, .5, 10.5),
  // half a unit off in y and z from the rigid (0, 1, 10); (0, -1, 10) likewise; (1, 0, 10) lies
  // on the joint's axis and does not move. At the rest pose nothing moves.
  const SkinningError error = rigid_binding_error(scene);
  EXPECT_EQ(error.samples, 6u);
  EXPECT_NEAR(error.max, std::sqrt(0.5), 1e-5);
  EXPECT_NEAR(error.mean, 2.0 * std::sqrt(0.5) / 6.0, 1e-5);
  // Over no animation only the rest pose is measured.
  Scene still = scene;
  still.animations.clear();
  EXPECT_EQ(rigid_binding_error(still).samples, 3u);
  EXPECT_EQ(rigid_binding_error(still).max, 0.0);
}

TEST(RiggingSkinningError, SharedCornersAreOneVertex) {
  Scene scene = joint_triangle();
  Triangle twin = scene.meshes[0].triangles[0];
  std::swap(twin.corners[0], twin.corners[1]);
  scene.meshes[0].triangles.push_back(twin);
  EXPECT_EQ(rigid_binding_error(scene).samples, 6u);
}

TEST(RiggingSkinningError, AnimationSubsetAndUnnormalisedWeights) {
  Scene scene = joint_triangle();
  for (Vertex& v : scene.meshes[0].triangles[0].corners) v.weights = {{0, 2.0f}, {1, 2.0f}};
  Animation other = scene.animations[0];
  other.poses[1].rotation = glm::vec3(0.0f); // a frame where nothing bends
  scene.animations.push_back(other);
  const SkinningError first = rigid_binding_error(scene, {0});
  EXPECT_NEAR(first.max, std::sqrt(0.5), 1e-5); // weights 2 + 2 act as 0.5 + 0.5
  EXPECT_EQ(first.samples, 6u);
  const SkinningError second = rigid_binding_error(scene, {1});
  EXPECT_EQ(second.samples, 6u);
  EXPECT_NEAR(second.max, 0.0, 1e-6);
  EXPECT_EQ(rigid_binding_error(scene).samples, 9u);
}

TEST(RiggingSkinningError, BindingToTheOnlyInfluenceIsExact) {
  Scene scene = make_bend_scene();
  for (Triangle& t : scene.meshes[0].triangles)
    for (Vertex& v : t.corners) v.weights = {{v.bone, 1.0f}};
  EXPECT_GT(rigid_binding_error(scene).samples, 0u);
  EXPECT_LT(rigid_binding_error(scene).max, 1e-5);
  // Rigid corners (no weights) are not sampled at all.
  for (Triangle& t : scene.meshes[0].triangles)
    for (Vertex& v : t.corners) v.weights.clear();
  EXPECT_EQ(rigid_binding_error(scene).samples, 0u);
}

TEST(RiggingSkinningError, MismatchedSkeletonFailsNamingTheCulprit) {
  Scene scene = joint_triangle();
  scene.meshes[0].triangles[0].corners[1].weights[1].bone = 7;
  try {
    rigid_binding_error(scene);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("mesh 'tube'"), std::string::npos) << e.what();
  }
  Scene short_animation = joint_triangle();
  short_animation.animations[0].bone_count = 1;
  EXPECT_THROW(rigid_binding_error(short_animation), Error);
  EXPECT_THROW(rigid_binding_error(joint_triangle(), {3}), Error);
}

} // namespace
} // namespace gb::test

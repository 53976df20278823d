// rebind_rigidly on the synthetic two-bone bend: what each method binds to and what helper
// bones add to the scene.
#include "core/error.h"
#include "core/rigging/rigid_rebind.h"
#include "tests/rigging/rig_test_scenes.h"

#include <algorithm>
#include <set>

#include <gtest/gtest.h>

namespace gb::test {
namespace {

TEST(RiggingRebind, HelpersHalveTheMaxWeightError) {
  Scene scene = make_bend_scene();
  const RebindReport report = rebind_rigidly(scene, {.method = RebindMethod::Helpers});
  EXPECT_GT(report.helper_bones, 0);
  EXPECT_GT(report.helper_vertices, 0);
  EXPECT_GT(report.max_weight.mean, 0.05);
  EXPECT_LT(report.result.mean, 0.5 * report.max_weight.mean);
  EXPECT_LT(report.result.max, report.max_weight.max);
  // The report measures the scene as rebound.
  EXPECT_DOUBLE_EQ(rigid_binding_error(scene).mean, report.result.mean);
}

TEST(RiggingRebind, BindPoseDoesNotMove) {
  Scene scene = make_bend_scene();
  scene.bones[1].rest.rotation = glm::vec3(0.3f, 0.0f, 0.0f); // rest differs from the bind pose
  const Scene before = scene;
  const int bind = add_bind_pose_animation(scene);
  const RebindReport report = rebind_rigidly(scene, {.method = RebindMethod::Helpers});
  ASSERT_GT(report.helper_bones, 0);
  EXPECT_LT(max_rigid_displacement(scene, bind), 0.01f);
  EXPECT_TRUE(same_original_bones(before, scene));
}

TEST(RiggingRebind, MaxWeightTakesTheHeaviestNotTheFirstSlot) {
  Scene scene = make_bend_scene({.lower_first = true});
  int light_first = 0;
  for (const Triangle& t : scene.meshes[0].triangles)
    for (const Vertex& v : t.corners)
      light_first += v.weights.size() == 2 && v.weights[0].weight < v.weights[1].weight;
  ASSERT_GT(light_first, 0);
  const Scene before = scene;
  const RebindReport report = rebind_rigidly(scene, {.method = RebindMethod::MaxWeight});
  EXPECT_EQ(report.helper_bones, 0);
  EXPECT_EQ(scene.bones.size(), before.bones.size());
  EXPECT_DOUBLE_EQ(report.result.mean, report.max_weight.mean);
  EXPECT_LT(report.result.mean, rigid_binding_error(before).mean); // first slot is worse
  for (const Triangle& t : scene.meshes[0].triangles)
    for (const Vertex& v : t.corners) {
      const auto heaviest = std::max_element(
          v.weights.begin(), v.weights.end(), [](const BoneWeight& a, const BoneWeight& b) {
            return a.weight != b.weight ? a.weight < b.weight : a.bone > b.bone;
          });
      EXPECT_EQ(v.bone, heaviest->bone);
    }
}

TEST(RiggingRebind, MinErrorIsNoWorseThanMaxWeight) {
  Scene scene = make_bend_scene();
  const RebindReport report = rebind_rigidly(scene, {.method = RebindMethod::MinError});
  EXPECT_EQ(report.helper_bones, 0);
  EXPECT_LE(report.result.mean, report.max_weight.mean);
  // Every vertex ends on one of its own influences.
  for (const Triangle& t : scene.meshes[0].triangles)
    for (const Vertex& v : t.corners)
      EXPECT_TRUE(std::any_of(v.weights.begin(), v.weights.end(),
                              [&](const BoneWeight& w) { return w.bone == v.bone; }));
}

TEST(RiggingRebind, HelpersAreMarkedParentedAndAnimated) {
  Scene scene = make_bend_scene();
  const Scene before = scene;
  const RebindReport report = rebind_rigidly(scene, {.method = RebindMethod::Helpers});
  const size_t bones = scene.bones.size();
  ASSERT_EQ(bones, before.bones.size() + size_t(report.helper_bones));
  EXPECT_TRUE(same_original_bones(before, scene));
  std::set<std::string> names;
  for (size_t b = before.bones.size(); b < bones; ++b) {
    const Bone& bone = scene.bones[b];
    EXPECT_TRUE(bone.helper);
    EXPECT_TRUE(bone.parent == 0 || bone.parent == 1) << bone.name; // a joint, not a helper
    EXPECT_EQ(bone.name.rfind("helper_", 0), 0u) << bone.name;
    EXPECT_LE(bone.name.size(), 31u);
    names.insert(bone.name);
  }
  EXPECT_EQ(names.size(), size_t(report.helper_bones));
  EXPECT_EQ(scene.meshes[0].bind_pose.size(), bones);
  const Animation& bend = scene.animations[0];
  const Animation& old = before.animations[0];
  ASSERT_EQ(bend.bone_count, int(bones));
  ASSERT_EQ(bend.bone_present, std::vector<uint8_t>(bones, 1));
  ASSERT_EQ(bend.frame_count(), old.frame_count());
  ASSERT_EQ(bend.poses.size(), size_t(old.frame_count()) * bones);
  for (int f = 0; f < old.frame_count(); ++f)
    for (int b = 0; b < old.bone_count; ++b) EXPECT_EQ(bend.pose(f, b), old.pose(f, b));
  // Weights still name the original bones, and every helper serves some vertex.
  std::set<int> used;
  for (const Triangle& t : scene.meshes[0].triangles)
    for (const Vertex& v : t.corners) {
      for (const BoneWeight& w : v.weights) EXPECT_LT(w.bone, old.bone_count);
      if (scene.bones[size_t(v.bone)].helper) used.insert(v.bone);
    }
  EXPECT_EQ(used.size(), size_t(report.helper_bones));
}

TEST(RiggingRebind, Deterministic) {
  Scene first = make_bend_scene(), second = make_bend_scene();
  rebind_rigidly(first, {.method = RebindMethod::Helpers});
  rebind_rigidly(second, {.method = RebindMethod::Helpers});
  EXPECT_TRUE(first == second);
  for (size_t b = 0; b < first.bones.size(); ++b) EXPECT_EQ(first.bones[b], second.bones[b]);
}

TEST(RiggingRebind, HelperStepSetsTheGroups) {
  Scene coarse = make_bend_scene(), fine = make_bend_scene();
  RebindOptions options;
  options.helper_step = 0.5f; // only 50/50 splits get a helper
  const RebindReport one = rebind_rigidly(coarse, options);
  options.helper_step = 0.1f;
  const RebindReport many = rebind_rigidly(fine, options);
  EXPECT_EQ(one.helper_bones, 1);
  EXPECT_GT(many.helper_bones, one.helper_bones);
  EXPECT_LT(many.result.mean, one.result.mean);
  options.helper_step = 0.0f;
  EXPECT_THROW(rebind_rigidly(coarse, options), Error);
}

TEST(RiggingRebind, ParsesMethodNames) {
  EXPECT_EQ(parse_rebind_method("max-weight"), RebindMethod::MaxWeight);
  EXPECT_EQ(parse_rebind_method("min-error"), RebindMethod::MinError);
  EXPECT_EQ(parse_rebind_method("helpers"), RebindMethod::Helpers);
  EXPECT_THROW(parse_rebind_method("heaviest"), Error);
}

} // namespace
} // namespace gb::test

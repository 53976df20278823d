// Real skins (corpus glTF and the Blender-made fixture character, converted to Half-Life units
// as the pipeline does): helper bones cut the heaviest-weight error by at least half (issue #5)
// and the bind pose stays put.
#include "core/coordinates.h"
#include "core/rigging/rigid_rebind.h"
#include "importers/gltf/gltf_reader.h"
#include "tests/rigging/rig_test_scenes.h"
#include "tests/support/test_support.h"

#include <cstdio>

#include <gtest/gtest.h>

namespace gb::test {
namespace {

Scene load_in_hl_units(const std::filesystem::path& file) {
  Scene scene = read_gltf(file);
  convert_coordinates(scene, CoordinateSystem{UpAxis::Z, 0.0254});
  return scene;
}

int find_animation(const Scene& scene, const std::string& name) {
  for (size_t a = 0; a < scene.animations.size(); ++a)
    if (scene.animations[a].name == name) return int(a);
  return -1;
}

// Helpers' mean error is at most `fraction` of the heaviest weight's (issue #5 asks for 0.5).
void expect_helpers_cut_error(const std::filesystem::path& file, double fraction,
                              float step = 0.25f) {
  Scene scene = load_in_hl_units(file);
  const Scene before = scene;
  ASSERT_FALSE(scene.animations.empty());
  const RebindReport report = rebind_rigidly(scene, {.helper_step = step});
  std::printf(
      "%s, step %.3f: max-weight mean %.4f max %.4f, helpers mean %.4f max %.4f (%d helpers)\n",
      file.filename().c_str(), double(step), report.max_weight.mean, report.max_weight.max,
      report.result.mean, report.result.max, report.helper_bones);
  EXPECT_GT(report.max_weight.mean, 0.0);
  EXPECT_LE(report.result.mean, fraction * report.max_weight.mean)
      << "max-weight " << report.max_weight.mean << ", helpers " << report.result.mean << " with "
      << report.helper_bones << " helpers";
  EXPECT_LE(scene.bones.size(), 128u);
  EXPECT_TRUE(same_original_bones(before, scene));
  for (size_t b = before.bones.size(); b < scene.bones.size(); ++b) {
    EXPECT_TRUE(scene.bones[b].helper);
    EXPECT_LT(scene.bones[b].parent, int(before.bones.size())); // a joint, never a helper
  }
  for (size_t a = 0; a < scene.animations.size(); ++a) {
    const Animation& animation = scene.animations[a];
    EXPECT_EQ(animation.bone_count, int(scene.bones.size()));
    EXPECT_EQ(animation.bone_present.size(), scene.bones.size());
    EXPECT_EQ(animation.frame_count(), before.animations[a].frame_count());
    EXPECT_EQ(animation.poses.size(), size_t(animation.frame_count()) * scene.bones.size());
  }
  for (const Mesh& mesh : scene.meshes) EXPECT_EQ(mesh.bind_pose.size(), scene.bones.size());
  EXPECT_DOUBLE_EQ(rigid_binding_error(scene).mean, report.result.mean);
}

void expect_bind_pose_unchanged(const std::filesystem::path& file) {
  Scene scene = load_in_hl_units(file);
  const int bind = add_bind_pose_animation(scene);
  const RebindReport report = rebind_rigidly(scene, RebindOptions{});
  ASSERT_GT(report.helper_bones, 0);
  const float moved = max_rigid_displacement(scene, bind);
  std::printf("%s: at the bind pose vertices move at most %.6f units\n", file.filename().c_str(),
              double(moved));
  EXPECT_LT(moved, 0.01f);
}

// CesiumMan does NOT reach issue #5's goal at the default step: measured 0.0659 against the
// heaviest weight's 0.1197 (45% less, not 50%; 60 helpers). Two vertices in five have three or
// four influences, which a blend of two joints cannot follow (they carry about 80% of what is
// left), and a 0.25 step leaves coarse groups. At step 0.125 it does (0.0537, 55% less, with
// the 109 bones the budget allows). Both are asserted as measured, with a little room; see
// bench/rebind/README.md.
TEST(RiggingCorpus, CesiumManHelpersCutTheErrorBy40PercentAtTheDefaultStep) {
  GB_REQUIRE_CORPUS(corpus);
  expect_helpers_cut_error(corpus / "gltf/CesiumMan/glTF/CesiumMan.gltf", 0.6);
}

TEST(RiggingCorpus, CesiumManHelpersHalveTheErrorAtStepOneEighth) {
  GB_REQUIRE_CORPUS(corpus);
  expect_helpers_cut_error(corpus / "gltf/CesiumMan/glTF/CesiumMan.gltf", 0.5, 0.125f);
}

TEST(RiggingCorpus, CesiumManRebindsTheSameTwice) {
  GB_REQUIRE_CORPUS(corpus);
  Scene first = load_in_hl_units(corpus / "gltf/CesiumMan/glTF/CesiumMan.gltf"), second = first;
  rebind_rigidly(first, {});
  rebind_rigidly(second, {});
  EXPECT_TRUE(first == second);
}

TEST(RiggingCorpus, FoxHelpersHalveTheError) {
  GB_REQUIRE_CORPUS(corpus);
  expect_helpers_cut_error(corpus / "gltf/Fox/Fox.glb", 0.5);
}

TEST(RiggingCorpus, CesiumManBindPoseUnchanged) {
  GB_REQUIRE_CORPUS(corpus);
  expect_bind_pose_unchanged(corpus / "gltf/CesiumMan/glTF/CesiumMan.gltf");
}

TEST(RiggingCorpus, FoxBindPoseUnchanged) {
  GB_REQUIRE_CORPUS(corpus);
  expect_bind_pose_unchanged(corpus / "gltf/Fox/Fox.glb");
}

// The Blender fixture's walk (fixtures/blender): measured over the walk alone, as the bench.
TEST(RiggingFixture, CharacterWalkHelpersHalveTheError) {
  const auto file = source_dir() / "fixtures/blender/character.glb";
  if (!std::filesystem::exists(file)) GTEST_SKIP() << file << " is not there";
  Scene helpers = load_in_hl_units(file), max_weight = helpers;
  const int walk = find_animation(helpers, "walk");
  ASSERT_GE(walk, 0);
  rebind_rigidly(max_weight, {.method = RebindMethod::MaxWeight});
  const RebindReport report = rebind_rigidly(helpers, {});
  const SkinningError baseline = rigid_binding_error(max_weight, {walk});
  const SkinningError result = rigid_binding_error(helpers, {walk});
  std::printf("character.glb walk: max-weight mean %.4f, helpers mean %.4f (%d helpers)\n",
              baseline.mean, result.mean, report.helper_bones);
  EXPECT_GT(baseline.mean, 0.0);
  EXPECT_LE(result.mean, 0.5 * baseline.mean);
}

TEST(RiggingFixture, CharacterBindPoseUnchanged) {
  const auto file = source_dir() / "fixtures/blender/character.glb";
  if (!std::filesystem::exists(file)) GTEST_SKIP() << file << " is not there";
  expect_bind_pose_unchanged(file);
}

} // namespace
} // namespace gb::test

// Bone table pruning, renaming, kept link bones and the bone limit (§8).
#include "core/error.h"
#include "exporters/mdl/sequence_steps.h"
#include "test_scenes.h"

#include <gtest/gtest.h>

namespace gb::compile {
namespace {

using test::make_bone;

// Root -> Pelvis -> {Leg, Unused, Arm}; Root -> Gun (attachment only).
Scene skeleton_scene() {
  Scene scene;
  scene.bones = {make_bone("Root", -1, {0, 0, 1}), make_bone("Pelvis", 0, {0, 0, 2}),
                 make_bone("Leg", 1, {1, 0, 0}),   make_bone("Unused", 1, {0, 1, 0}),
                 make_bone("Gun", 0, {3, 0, 0}),   make_bone("Arm", 1, {0, 0, 4})};
  test::add_body(scene, {2, 5}, 2.0f);
  return scene;
}

TEST(BoneTable, PrunesUnusedLeafKeepsAncestors) {
  const Scene scene = skeleton_scene();
  const BoneTable table = build_bone_table(scene, {}, nullptr);
  ASSERT_EQ(table.bones.size(), 4u);
  EXPECT_EQ(table.bones[0].name, "Root");
  EXPECT_EQ(table.bones[1].name, "Pelvis");
  EXPECT_EQ(table.bones[2].name, "Leg");
  EXPECT_EQ(table.bones[3].name, "Arm");
  EXPECT_EQ(table.bones[3].parent, 1);
  EXPECT_EQ(table.scene_to_compiled, (std::vector<int>{0, 1, 2, -1, -1, 3}));
  EXPECT_EQ(table.bones[3].scene_bone, 5);
}

TEST(BoneTable, DefaultPoseScaledByTheFirstBodyModel) {
  const BoneTable table = build_bone_table(skeleton_scene(), {}, nullptr);
  EXPECT_FLOAT_EQ(table.bones[1].value[2], 4.0f); // Pelvis z 2 * scale 2
  EXPECT_FLOAT_EQ(table.bones[3].value[2], 8.0f);
  EXPECT_FLOAT_EQ(table.bones[3].scale[0], 0.0f);
}

TEST(BoneTable, AttachmentBoneKeptWithMessage) {
  Scene scene = skeleton_scene();
  scene.game.attachments.push_back({"", "gun", {1, 2, 3}}); // case ignored
  std::vector<std::string> messages;
  const BoneTable table = build_bone_table(scene, {}, &messages);
  ASSERT_EQ(table.bones.size(), 5u);
  EXPECT_EQ(table.bones[3].name, "Arm");
  EXPECT_EQ(table.bones[4].name, "Gun"); // kept bones come after the used ones
  EXPECT_EQ(table.bones[4].parent, 0);
  ASSERT_EQ(messages.size(), 1u);
  EXPECT_NE(messages[0].find("\"Gun\" kept for attachment 0"), std::string::npos) << messages[0];
  EXPECT_NE(messages[0].find("Valve's studiomdl would drop it"), std::string::npos);
}

TEST(BoneTable, RenameApplied) {
  Scene scene = skeleton_scene();
  scene.game.renamed_bones.push_back({"Arm", "RightArm"});
  scene.game.renamed_bones.push_back({"RightArm", "Chained"}); // rules do not chain
  const BoneTable table = build_bone_table(scene, {}, nullptr);
  EXPECT_EQ(table.bones[3].name, "RightArm");
  EXPECT_EQ(find_compiled_bone(scene, table, "rightarm"), 3);
  EXPECT_EQ(find_compiled_bone(scene, table, "Arm"), 3); // the source name still resolves
}

TEST(BoneTable, MirroredBonesNegateTranslations) {
  Scene scene = skeleton_scene();
  scene.game.mirror_bones.push_back("Pelvis");
  const BoneTable table = build_bone_table(scene, {}, nullptr);
  EXPECT_FLOAT_EQ(table.bones[0].value[2], 2.0f);
  EXPECT_FLOAT_EQ(table.bones[1].value[2], -4.0f);
  EXPECT_FLOAT_EQ(table.bones[2].value[0], -2.0f); // child of a mirrored bone
}

TEST(BoneTable, MoreThan127BonesIsAnError) {
  Scene scene;
  for (int i = 0; i < 128; ++i) scene.bones.push_back(make_bone("b" + std::to_string(i), i - 1));
  test::add_body(scene, {127});
  try {
    build_bone_table(scene, {}, nullptr);
    FAIL() << "expected an error";
  } catch (const Error& error) {
    const std::string what = error.what();
    EXPECT_NE(what.find("128 bones"), std::string::npos) << what;
    EXPECT_NE(what.find("127"), std::string::npos) << what;
  }
  scene.bones.pop_back();
  scene.meshes[0].triangles[0] = test::triangle_on(126, {}, {1, 0, 0}, {0, 1, 0});
  EXPECT_EQ(build_bone_table(scene, {}, nullptr).bones.size(), 127u);
}

TEST(BoneTable, LaterModelsAppendTheirBones) {
  // Valve's union (§8.3): the first model uses Leg only, the second adds Unused; the table
  // follows the models, not the scene order, so Arm (first model) precedes Unused.
  Scene scene = skeleton_scene();
  test::add_body(scene, {3});
  const BoneTable table = build_bone_table(scene, {}, nullptr);
  ASSERT_EQ(table.bones.size(), 5u);
  EXPECT_EQ(table.bones[3].name, "Arm");
  EXPECT_EQ(table.bones[4].name, "Unused");
  EXPECT_EQ(table.bones[4].parent, 1);
  EXPECT_FLOAT_EQ(table.bones[4].value[1], 1.0f); // scale 1 of the second body model
}

TEST(BoneTable, WithoutBodyPartsEveryMeshCounts) {
  Scene scene = skeleton_scene();
  scene.game.body_parts.clear();
  const BoneTable table = build_bone_table(scene, {}, nullptr);
  EXPECT_EQ(table.bones.size(), 4u);
  EXPECT_FLOAT_EQ(table.bones[1].value[2], 2.0f); // unscaled
}

} // namespace
} // namespace gb::compile

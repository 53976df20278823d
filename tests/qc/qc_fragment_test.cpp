// QC fragments applied to a converted model: sequences gain activities, events and motion
// flags; names the model lacks and reference meshes are clear errors.
#include "core/error.h"
#include "core/file_source.h"
#include "importers/qc/qc_fragment.h"

#include <gtest/gtest.h>

namespace gb {
namespace {

Scene converted_model() {
  Scene scene;
  scene.bones = {{"hips", -1, {}}};
  scene.materials = {{"skin.bmp", 0}};
  for (const char* name : {"walk", "Armature|idle"}) {
    Animation a;
    a.name = name;
    a.fps = 24.0f;
    a.bone_count = 1;
    a.bone_present = {1};
    a.poses = {BonePose{}, BonePose{}};
    scene.animations.push_back(a);
  }
  Sequence walk;
  walk.name = "walk";
  walk.blends = {0};
  walk.fps = 24.0f;
  walk.loop = true;
  Sequence idle = walk;
  idle.name = "Armature_idle";
  idle.blends = {1};
  scene.game.sequences = {walk, idle};
  return scene;
}

Scene apply(const std::string& text) {
  MemoryFileSource files;
  files.add("m/character.qci", text);
  Scene scene = converted_model();
  apply_qc_fragment(scene, "m/character.qci", &files);
  return scene;
}

std::string error_of(const std::string& text) {
  try {
    apply(text);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(QcFragment, AddsToTheConvertedSequence) {
  const Scene scene =
      apply("$sequence walk walk LX ACT_WALK 1 { event 1004 3 \"common/npc_step1.wav\" }\n"
            "$eyeposition 0 0 64\n$attachment 0 hips 1 2 3\n");
  ASSERT_EQ(scene.game.sequences.size(), 2u);
  const Sequence& walk = scene.game.sequences[0];
  EXPECT_EQ(walk.activity_name, "ACT_WALK");
  EXPECT_EQ(walk.activity_weight, 1);
  EXPECT_EQ(walk.motion, uint32_t(kMotionLX));
  EXPECT_TRUE(walk.loop) << "kept from the conversion";
  EXPECT_EQ(walk.fps, 24.0f);
  ASSERT_EQ(walk.events.size(), 1u);
  EXPECT_EQ(walk.events[0].event, 1004);
  EXPECT_EQ(walk.events[0].options, "common/npc_step1.wav");
  EXPECT_EQ(scene.game.eye_position, glm::vec3(0, 0, 64));
  ASSERT_EQ(scene.game.attachments.size(), 1u);
  EXPECT_EQ(scene.game.attachments[0].bone, "hips");
}

TEST(QcFragment, NewSequenceByAnimationNameTakesItsRate) {
  const Scene scene =
      apply("$sequence look \"armature|IDLE\" ACT_IDLE 1\n$sequence fast walk fps 60\n");
  ASSERT_EQ(scene.game.sequences.size(), 4u);
  EXPECT_EQ(scene.game.sequences[2].name, "look");
  EXPECT_EQ(scene.game.sequences[2].blends, std::vector<int>{1});
  EXPECT_EQ(scene.game.sequences[2].fps, 24.0f);
  EXPECT_FALSE(scene.game.sequences[2].loop);
  EXPECT_EQ(scene.game.sequences[3].fps, 60.0f);
}

TEST(QcFragment, TextureRenderModeOnTheModelsTexture) {
  const Scene scene = apply("$texrendermode skin.bmp masked\n");
  EXPECT_TRUE(scene.materials[0].flags & kMasked);
}

TEST(QcFragment, UnknownNamesAndMeshesAreErrorsWithPositions) {
  EXPECT_NE(error_of("\n$sequence run run\n").find("m/character.qci:2"), std::string::npos);
  EXPECT_NE(error_of("$sequence run run\n").find("has: walk, Armature|idle"), std::string::npos);
  EXPECT_NE(error_of("$texrendermode other.bmp additive\n").find("no texture called"),
            std::string::npos);
  EXPECT_NE(error_of("$body head head.smd\n").find("cannot add reference meshes"),
            std::string::npos);
}

TEST(QcFragment, MissingFragmentNamesTheFile) {
  Scene scene = converted_model();
  MemoryFileSource files;
  try {
    apply_qc_fragment(scene, "m/none.qci", &files);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("none.qci"), std::string::npos);
  }
}

} // namespace
} // namespace gb

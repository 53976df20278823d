// Root turn, loop fix-up and LX/XR motion extraction (§6, §10.2, §10.4, §10.5).
#include "exporters/mdl/sequence_steps.h"
#include "test_scenes.h"

#include <gtest/gtest.h>

namespace gb::compile {
namespace {

constexpr float kHalfPi = 1.57079632679f;

// One root bone walking 10 units per frame toward SMD -Y (the way a character faces), with a
// child that stays put.
Scene walk_scene(int frames) {
  Scene scene;
  scene.bones = {test::make_bone("Root", -1), test::make_bone("Spine", 0, {0, 0, 5})};
  test::add_body(scene, {1});
  Animation walk = test::rest_animation(scene, "walk", frames);
  for (int f = 0; f < frames; ++f) walk.pose(f, 0).position = {0.0f, -10.0f * float(f), 3.0f};
  scene.animations.push_back(walk);
  Sequence sequence = test::make_sequence("walk", 0);
  sequence.motion = kMotionLX;
  scene.game.sequences.push_back(sequence);
  return scene;
}

TEST(Motion, RootIsTurnedNinetyDegrees) {
  const Scene scene = walk_scene(5);
  const BoneTable table = build_bone_table(scene, {}, nullptr);
  const SequenceFrames frames =
      read_sequence_frames(scene, scene.game.sequences[0], table, {}, nullptr);
  ASSERT_EQ(frames.frame_count, 5);
  const BonePose& last = frames.blends[0].at(4, 0);
  EXPECT_NEAR(last.position.x, 40.0f, 1e-4f); // SMD -Y is engine +X
  EXPECT_NEAR(last.position.y, 0.0f, 1e-4f);
  EXPECT_NEAR(last.rotation.z, kHalfPi, 1e-6f);
  EXPECT_EQ(frames.blends[0].at(4, 1).position, glm::vec3(0, 0, 5)); // children are not turned
}

TEST(Motion, LinearMotionExtractedAndSubtracted) {
  const Scene scene = walk_scene(5);
  const BoneTable table = build_bone_table(scene, {}, nullptr);
  SequenceFrames frames = read_sequence_frames(scene, scene.game.sequences[0], table, {}, nullptr);
  const glm::vec3 movement = extract_linear_motion(frames, kMotionLX, table.bones);
  EXPECT_NEAR(movement.x, 40.0f, 1e-4f);
  EXPECT_EQ(movement.y, 0.0f);
  EXPECT_EQ(movement.z, 0.0f);
  for (int f = 0; f < 5; ++f) {
    EXPECT_NEAR(frames.blends[0].at(f, 0).position.x, 0.0f, 1e-4f) << "frame " << f;
    EXPECT_NEAR(frames.blends[0].at(f, 0).position.z, 3.0f, 1e-6f);
  }
}

TEST(Motion, LinearMovementInCompiledSequence) {
  const Scene scene = walk_scene(5);
  const BoneTable table = build_bone_table(scene, {}, nullptr);
  compiled::Model model;
  model.bones = table.bones;
  compile_sequences(scene, table, {}, model, nullptr);
  ASSERT_EQ(model.sequences.size(), 1u);
  EXPECT_NEAR(model.sequences[0].linear_movement.x, 40.0f, 1e-4f);
  EXPECT_EQ(model.sequences[0].motion_type, uint32_t(kMotionLX));
  EXPECT_TRUE(model.sequences[0].blends[0][0].channels[0].empty());  // x fully extracted
  EXPECT_FALSE(model.sequences[0].blends[0][0].channels[5].empty()); // the turn
}

TEST(Motion, SingleFrameHasNoLinearMovement) {
  const Scene scene = walk_scene(1);
  const BoneTable table = build_bone_table(scene, {}, nullptr);
  SequenceFrames frames = read_sequence_frames(scene, scene.game.sequences[0], table, {}, nullptr);
  EXPECT_EQ(extract_linear_motion(frames, kMotionLX, table.bones), glm::vec3(0.0f));
}

TEST(Motion, LoopFixUpCopiesFrameZeroExceptLinearAxes) {
  Scene scene = walk_scene(3);
  scene.animations[0].pose(2, 1).rotation = {0.3f, 0.0f, 0.0f};
  scene.animations[0].pose(2, 1).position = {1.0f, 2.0f, 9.0f};
  const BoneTable table = build_bone_table(scene, {}, nullptr);
  SequenceFrames frames = read_sequence_frames(scene, scene.game.sequences[0], table, {}, nullptr);
  fix_up_loop(frames, kMotionLX);
  const BonePose& child = frames.blends[0].at(2, 1);
  EXPECT_EQ(child.rotation, glm::vec3(0.0f));
  EXPECT_EQ(child.position, glm::vec3(1.0f, 0.0f, 5.0f)); // x (LX) kept, y and z from frame 0
  EXPECT_NEAR(frames.blends[0].at(2, 0).position.x, 20.0f, 1e-4f); // the walk survives for LX
}

TEST(Motion, RotationFreezeKeepsFrameZero) {
  Scene scene = walk_scene(3);
  for (int f = 0; f < 3; ++f)
    scene.animations[0].pose(f, 0).rotation = {0.1f * float(f), 0.2f * float(f), 0.0f};
  const BoneTable table = build_bone_table(scene, {}, nullptr);
  SequenceFrames frames = read_sequence_frames(scene, scene.game.sequences[0], table, {}, nullptr);
  freeze_root_rotations(frames, kMotionXR, table.bones);
  EXPECT_EQ(frames.blends[0].at(2, 0).rotation.x, 0.0f);
  EXPECT_NEAR(frames.blends[0].at(2, 0).rotation.y, 0.4f, 1e-6f);
}

TEST(Motion, OriginRotateAndScale) {
  Scene scene = walk_scene(1);
  scene.animations[0].pose(0, 0).position = {1.0f, 0.0f, 3.0f};
  Sequence& sequence = scene.game.sequences[0];
  sequence.origin = {1.0f, -2.0f, 0.0f};
  sequence.rotate_degrees = 90.0f; // 180 degrees in all
  sequence.scale = 2.0f;
  const BoneTable table = build_bone_table(scene, {}, nullptr);
  const SequenceFrames frames = read_sequence_frames(scene, sequence, table, {}, nullptr);
  const BonePose& root = frames.blends[0].at(0, 0);
  // (1,0,3) - (1,-2,0) = (0,2,3); turned 180 -> (0,-2,3); scaled -> (0,-4,6)
  EXPECT_NEAR(root.position.x, 0.0f, 1e-5f);
  EXPECT_NEAR(root.position.y, -4.0f, 1e-5f);
  EXPECT_NEAR(root.position.z, 6.0f, 1e-5f);
  EXPECT_NEAR(root.rotation.z, -2 * kHalfPi, 1e-5f); // pi wrapped into [-pi, pi)
}

} // namespace
} // namespace gb::compile

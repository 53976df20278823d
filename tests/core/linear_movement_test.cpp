#include "core/linear_movement.h"

#include <gtest/gtest.h>

namespace {

gb::Scene walking_scene() {
  gb::Scene scene;
  scene.bones = {{"root", -1, {}, false}, {"leg", 0, {}, false}};
  gb::Animation walk;
  walk.name = "walk";
  walk.bone_count = 2;
  walk.bone_present = {1, 1};
  walk.poses.resize(3 * 2);
  scene.animations.push_back(walk);
  gb::Sequence sequence;
  sequence.name = "walk";
  sequence.blends = {0};
  sequence.motion = gb::kMotionLX;
  sequence.linear_movement = {10.0f, 0.0f, 0.0f}; // engine forward
  scene.game.sequences.push_back(sequence);
  return scene;
}

} // namespace

TEST(LinearMovement, EngineForwardTravelReturnsAsSmdMinusY) {
  gb::Scene scene = walking_scene();
  gb::restore_linear_movement(scene);
  const gb::Animation& walk = scene.animations[0];
  EXPECT_EQ(walk.pose(0, 0).position, glm::vec3(0.0f));
  EXPECT_EQ(walk.pose(1, 0).position, glm::vec3(0.0f, -5.0f, 0.0f));
  EXPECT_EQ(walk.pose(2, 0).position, glm::vec3(0.0f, -10.0f, 0.0f));
  EXPECT_EQ(walk.pose(2, 1).position, glm::vec3(0.0f)); // child bones ride along unchanged
}

TEST(LinearMovement, OnlySequencesWithLinearFlagsAndSharedAnimationsOnce) {
  gb::Scene scene = walking_scene();
  scene.game.sequences.push_back(scene.game.sequences[0]); // a second user of the same SMD
  gb::restore_linear_movement(scene);
  EXPECT_EQ(scene.animations[0].pose(2, 0).position, glm::vec3(0.0f, -10.0f, 0.0f));

  gb::Scene still = walking_scene();
  still.game.sequences[0].motion = gb::kMotionX; // X alone is a runtime flag: nothing baked
  gb::restore_linear_movement(still);
  EXPECT_EQ(still.animations[0].pose(2, 0).position, glm::vec3(0.0f));
}

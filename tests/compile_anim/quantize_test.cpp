// Scale choice and quantisation (studiomdl-behaviour.md §10.9, §10.11).
#include "exporters/mdl/sequence_steps.h"

#include <gtest/gtest.h>

#include <cmath>

namespace gb::compile {
namespace {

constexpr float kPi = 3.14159265358979323846f;

TEST(Quantize, InitialRangeGivesSmallestSteps) {
  EXPECT_FLOAT_EQ(choose_scale(-128.0f, 128.0f), 128.0f / 32767.0f);
  EXPECT_FLOAT_EQ(choose_scale(-kPi / 8, kPi / 8), (kPi / 8) / 32767.0f);
}

TEST(Quantize, LargerNegativeBoundDividesBy32768) {
  EXPECT_FLOAT_EQ(choose_scale(-200.0f, 128.0f), 200.0f / 32768.0f);
  EXPECT_FLOAT_EQ(choose_scale(-128.0f, 300.0f), 300.0f / 32767.0f);
  EXPECT_FLOAT_EQ(choose_scale(-300.0f, 300.0f), 300.0f / 32767.0f); // tie: upper bound
}

TEST(Quantize, TruncatesTowardZero) {
  const float step = 0.5f;
  EXPECT_EQ(quantize_delta(0.99f, step), 1);
  EXPECT_EQ(quantize_delta(0.95f * step, step), 0);
  EXPECT_EQ(quantize_delta(-0.95f * step, step), 0);
  EXPECT_EQ(quantize_delta(-1.9f * step, step), -1);
  EXPECT_EQ(quantize_delta(300.0f, 300.0f / 32767.0f), 32767);
  EXPECT_EQ(quantize_delta(-200.0f, 200.0f / 32768.0f), -32768);
}

TEST(Quantize, RotationDeltaIsWrapped) {
  compiled::Bone bone;
  bone.value = {0, 0, 0, 0, 0, 3.0f};
  BonePose pose;
  pose.rotation.z = -3.0f; // 6 radians apart, but only 2pi - 6 the short way
  EXPECT_NEAR(channel_delta(pose, bone, 5), 2 * kPi - 6.0f, 1e-5f);
}

TEST(Quantize, ScalesWidenOverAllSequences) {
  std::vector<compiled::Bone> bones(1);
  bones[0].value = {10, 0, 0, 0, 0, 0};
  SequenceFrames a, b;
  for (SequenceFrames* frames : {&a, &b}) {
    frames->frame_count = 1;
    frames->blends.resize(1);
    frames->blends[0].frame_count = 1;
    frames->blends[0].bone_count = 1;
    frames->blends[0].poses.resize(1);
  }
  a.blends[0].at(0, 0).position.x = 10 + 256.0f; // delta +256
  b.blends[0].at(0, 0).position.y = -300.0f;     // delta -300
  b.blends[0].at(0, 0).rotation.x = 1.0f;        // beyond pi/8
  const std::vector<SequenceFrames> all{a, b};
  choose_quantisation_scales(all, bones);
  EXPECT_FLOAT_EQ(bones[0].scale[0], 256.0f / 32767.0f);
  EXPECT_FLOAT_EQ(bones[0].scale[1], 300.0f / 32768.0f);
  EXPECT_FLOAT_EQ(bones[0].scale[2], 128.0f / 32767.0f);
  EXPECT_FLOAT_EQ(bones[0].scale[3], 1.0f / 32767.0f);
  EXPECT_FLOAT_EQ(bones[0].scale[5], (kPi / 8) / 32767.0f);
}

} // namespace
} // namespace gb::compile

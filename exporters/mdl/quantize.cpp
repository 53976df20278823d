// Quantisation of animation channels (studiomdl-behaviour.md §10.9, §10.11) and their
// run-length encoding into compiled streams.
#include "core/math.h"
#include "exporters/mdl/anim_rle.h"
#include "exporters/mdl/sequence_steps.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace gb::compile {
namespace {

constexpr float kPi = 3.14159265358979323846f;
constexpr float kInitialPositionRange = 128.0f;  // units
constexpr float kInitialRotationRange = kPi / 8; // radians

// Per bone channel, the range its deltas span.
struct ChannelRange {
  float low = 0.0f;
  float high = 0.0f;
};

float pose_channel(const BonePose& pose, int channel) {
  return channel < 3 ? pose.position[channel] : pose.rotation[channel - 3];
}

std::vector<std::array<ChannelRange, 6>> initial_ranges(size_t bone_count) {
  std::array<ChannelRange, 6> start;
  for (int c = 0; c < 6; ++c) {
    const float bound = c < 3 ? kInitialPositionRange : kInitialRotationRange;
    start[size_t(c)] = {-bound, bound};
  }
  return std::vector<std::array<ChannelRange, 6>>(bone_count, start);
}

void widen_by_blend(const BlendPoses& blend, const std::vector<compiled::Bone>& bones,
                    std::vector<std::array<ChannelRange, 6>>& ranges) {
  for (int f = 0; f < blend.frame_count; ++f)
    for (int b = 0; b < blend.bone_count; ++b)
      for (int c = 0; c < 6; ++c) {
        const float delta = channel_delta(blend.at(f, b), bones[size_t(b)], c);
        ChannelRange& range = ranges[size_t(b)][size_t(c)];
        range.low = std::min(range.low, delta);
        range.high = std::max(range.high, delta);
      }
}

std::vector<int16_t> quantized_channel(const BlendPoses& blend, const compiled::Bone& bone,
                                       int bone_index, int channel) {
  std::vector<int16_t> values(size_t(blend.frame_count));
  for (int f = 0; f < blend.frame_count; ++f)
    values[size_t(f)] = quantize_delta(channel_delta(blend.at(f, bone_index), bone, channel),
                                       bone.scale[size_t(channel)]);
  return values;
}

} // namespace

float channel_delta(const BonePose& pose, const compiled::Bone& bone, int channel) {
  const float delta = pose_channel(pose, channel) - bone.value[size_t(channel)];
  return channel < 3 ? delta : wrap_angle(delta);
}

float choose_scale(float low, float high) {
  if (-low > high) return low / -32768.0f;
  return high / 32767.0f;
}

void choose_quantisation_scales(std::span<const SequenceFrames> sequences,
                                std::vector<compiled::Bone>& bones) {
  std::vector<std::array<ChannelRange, 6>> ranges = initial_ranges(bones.size());
  for (const SequenceFrames& frames : sequences)
    for (const BlendPoses& blend : frames.blends) widen_by_blend(blend, bones, ranges);
  for (size_t b = 0; b < bones.size(); ++b)
    for (size_t c = 0; c < 6; ++c)
      bones[b].scale[c] = choose_scale(ranges[b][c].low, ranges[b][c].high);
}

int16_t quantize_delta(float delta, float scale) {
  if (scale == 0.0f) return 0;
  // Single-precision division as in studiomdl: the extreme delta then gives exactly +-32767
  // (a double quotient lands just below it and truncates one step short).
  const float steps = std::trunc(delta / scale);
  return int16_t(std::clamp(steps, -32768.0f, 32767.0f)); // the clamp only catches rounding
}

std::vector<std::vector<compiled::BoneAnimation>>
encode_sequence_animation(const SequenceFrames& frames, const std::vector<compiled::Bone>& bones) {
  std::vector<std::vector<compiled::BoneAnimation>> blends;
  for (const BlendPoses& blend : frames.blends) {
    std::vector<compiled::BoneAnimation> animations(bones.size());
    for (size_t b = 0; b < bones.size(); ++b)
      for (int c = 0; c < 6; ++c)
        animations[b].channels[size_t(c)] =
            encode_anim_channel(quantized_channel(blend, bones[b], int(b), c));
    blends.push_back(std::move(animations));
  }
  return blends;
}

} // namespace gb::compile

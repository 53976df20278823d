// Loop fix-up and motion extraction (studiomdl-behaviour.md §10.2, §10.4, §10.5). Positions
// are already in engine axes (after the root turn), so LX is the engine's forward axis.
#include "exporters/mdl/sequence_steps.h"

#include <glm/vec3.hpp>
#include <glm/vector_relational.hpp>

namespace gb::compile {
namespace {

// Which translation axes LX/LY/LZ cover.
glm::bvec3 linear_axes(uint32_t motion) {
  return {(motion & kMotionLX) != 0, (motion & kMotionLY) != 0, (motion & kMotionLZ) != 0};
}

glm::bvec3 frozen_rotation_axes(uint32_t motion) {
  return {(motion & kMotionXR) != 0, (motion & kMotionYR) != 0, (motion & kMotionZR) != 0};
}

bool is_root(const std::vector<compiled::Bone>& bones, int bone) {
  return bones[size_t(bone)].parent < 0;
}

} // namespace

void fix_up_loop(SequenceFrames& frames, uint32_t motion) {
  if (frames.frame_count < 2) return;
  const glm::bvec3 linear = linear_axes(motion);
  const int last = frames.frame_count - 1;
  for (BlendPoses& blend : frames.blends)
    for (int b = 0; b < blend.bone_count; ++b) {
      const BonePose& first = blend.at(0, b);
      BonePose& end = blend.at(last, b);
      end.rotation = first.rotation;
      for (int axis = 0; axis < 3; ++axis)
        if (!linear[axis]) end.position[axis] = first.position[axis];
    }
}

glm::vec3 extract_linear_motion(SequenceFrames& frames, uint32_t motion,
                                const std::vector<compiled::Bone>& bones) {
  const glm::bvec3 linear = linear_axes(motion);
  if (!glm::any(linear) || frames.frame_count < 2 || bones.empty()) return glm::vec3(0.0f);
  const int last = frames.frame_count - 1;
  const BlendPoses& reference = frames.blends[0];
  glm::vec3 movement = reference.at(last, 0).position - reference.at(0, 0).position;
  for (int axis = 0; axis < 3; ++axis)
    if (!linear[axis]) movement[axis] = 0.0f;
  for (BlendPoses& blend : frames.blends)
    for (int f = 0; f < blend.frame_count; ++f) {
      const float fraction = float(f) / float(last);
      for (int b = 0; b < blend.bone_count; ++b)
        if (is_root(bones, b)) blend.at(f, b).position -= movement * fraction;
    }
  return movement;
}

void freeze_root_rotations(SequenceFrames& frames, uint32_t motion,
                           const std::vector<compiled::Bone>& bones) {
  const glm::bvec3 frozen = frozen_rotation_axes(motion);
  if (!glm::any(frozen)) return;
  for (BlendPoses& blend : frames.blends)
    for (int b = 0; b < blend.bone_count; ++b) {
      if (!is_root(bones, b)) continue;
      const glm::vec3 first = blend.at(0, b).rotation;
      for (int f = 1; f < blend.frame_count; ++f)
        for (int axis = 0; axis < 3; ++axis)
          if (frozen[axis]) blend.at(f, b).rotation[axis] = first[axis];
    }
}

} // namespace gb::compile

// The frames rigid rebinding is measured over, and the skinning transforms at each of them.
// A frame is a local pose for every scene bone: the rest pose first, then every frame of the
// measured animations in order (a bone an animation does not carry takes its Bone::rest).
#pragma once

#include "core/scene.h"

#include <vector>

#include <glm/mat4x4.hpp>

namespace gb {

struct MeasuredFrames {
  std::vector<std::vector<BonePose>> poses;  // [frame][bone], frame 0 = the rest pose
  std::vector<std::vector<glm::mat4>> world; // [frame][bone] model-space matrices
  // first[k]: index of frame 0 of the k-th measured animation (see `animations`).
  std::vector<size_t> first;
  std::vector<int> animations; // the measured animations, indices into Scene::animations
};

// Frames of `animations` (empty = every animation of the scene), plus the rest pose. Throws
// gb::Error naming the animation when its bone_count or arrays do not match the scene's bones.
MeasuredFrames measure_frames(const Scene& scene, const std::vector<int>& animations);

// Skinning transforms S_b(f) = W_b(f) * inverse(B_b) of every bone at every frame for one
// bind pose (B_b = world matrix of bone b in `bind_pose`), frame-major.
struct SkinTransforms {
  size_t bone_count = 0;
  std::vector<glm::mat4> matrices; // [frame * bone_count + bone]
  const glm::mat4* frame(size_t f) const { return matrices.data() + f * bone_count; }
  size_t frame_count() const { return bone_count ? matrices.size() / bone_count : 0; }
};

SkinTransforms skin_transforms(const std::vector<Bone>& bones, const MeasuredFrames& frames,
                               const std::vector<BonePose>& bind_pose);

// Linear blend skinning of a bind-space point with the transforms of one frame.
glm::vec3 blend_skinned(const glm::mat4* transforms, const std::vector<BoneWeight>& weights,
                        const glm::vec3& position);

} // namespace gb

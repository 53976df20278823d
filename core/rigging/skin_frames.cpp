#include "core/rigging/skin_frames.h"

#include "core/error.h"
#include "core/math.h"

namespace gb {
namespace {

void check_animation(const Scene& scene, int index) {
  if (index < 0 || size_t(index) >= scene.animations.size())
    fail_in_file("animation " + std::to_string(index), "no such animation in the scene");
  const Animation& animation = scene.animations[size_t(index)];
  if (size_t(animation.bone_count) != scene.bones.size() ||
      animation.bone_present.size() != scene.bones.size() ||
      animation.poses.size() % scene.bones.size() != 0)
    fail_in_file("animation '" + animation.name + "'",
                 "has " + std::to_string(animation.bone_count) + " bones, the scene " +
                     std::to_string(scene.bones.size()));
}

std::vector<BonePose> rest_poses(const std::vector<Bone>& bones) {
  std::vector<BonePose> poses;
  poses.reserve(bones.size());
  for (const Bone& bone : bones) poses.push_back(bone.rest);
  return poses;
}

} // namespace

MeasuredFrames measure_frames(const Scene& scene, const std::vector<int>& animations) {
  MeasuredFrames frames;
  frames.animations = animations;
  if (animations.empty())
    for (size_t a = 0; a < scene.animations.size(); ++a) frames.animations.push_back(int(a));
  const std::vector<BonePose> rest = rest_poses(scene.bones);
  frames.poses.push_back(rest);
  if (!scene.bones.empty()) {
    for (int index : frames.animations) {
      check_animation(scene, index);
      const Animation& animation = scene.animations[size_t(index)];
      frames.first.push_back(frames.poses.size());
      for (int f = 0; f < animation.frame_count(); ++f) {
        std::vector<BonePose> pose = rest;
        for (size_t b = 0; b < pose.size(); ++b)
          if (animation.bone_present[b]) pose[b] = animation.pose(f, int(b));
        frames.poses.push_back(std::move(pose));
      }
    }
  }
  frames.world.reserve(frames.poses.size());
  for (const std::vector<BonePose>& pose : frames.poses)
    frames.world.push_back(world_matrices(scene.bones, pose));
  return frames;
}

SkinTransforms skin_transforms(const std::vector<Bone>& bones, const MeasuredFrames& frames,
                               const std::vector<BonePose>& bind_pose) {
  std::vector<glm::mat4> inverse_bind = world_matrices(bones, bind_pose);
  for (glm::mat4& m : inverse_bind) m = glm::inverse(m);
  SkinTransforms skin;
  skin.bone_count = bones.size();
  skin.matrices.reserve(frames.world.size() * bones.size());
  for (const std::vector<glm::mat4>& world : frames.world)
    for (size_t b = 0; b < bones.size(); ++b) skin.matrices.push_back(world[b] * inverse_bind[b]);
  return skin;
}

glm::vec3 blend_skinned(const glm::mat4* transforms, const std::vector<BoneWeight>& weights,
                        const glm::vec3& position) {
  const glm::vec4 p(position, 1.0f);
  glm::vec3 sum(0.0f);
  for (const BoneWeight& w : weights) sum += w.weight * glm::vec3(transforms[size_t(w.bone)] * p);
  return sum;
}

} // namespace gb

#include "core/rigging/helper_bones.h"

#include "core/math.h"
#include "core/strings.h"

#include <algorithm>
#include <cmath>

namespace gb {
namespace {

constexpr size_t kMaxBoneName = 31;

bool is_taken(const std::vector<std::string>& taken, const std::string& name) {
  return std::any_of(taken.begin(), taken.end(),
                     [&](const std::string& t) { return equals_ignore_case(t, name); });
}

BonePose local_pose(const glm::mat4& parent_world, const glm::mat4& world) {
  const glm::mat4 local = glm::inverse(parent_world) * world;
  return BonePose{glm::vec3(local[3]), matrix_to_euler(glm::mat3(local))};
}

// The local pose of the helper at measured frame `frame`.
BonePose frame_pose(const SkinSamples& samples, const HelperGroup& group, size_t frame) {
  return local_pose(samples.frames.world[frame][size_t(group.parent)], group.world[frame]);
}

BonePose bind_local_pose(const Scene& scene, const SkinSamples& samples, const HelperGroup& group) {
  const Mesh& mesh = scene.meshes[size_t(samples.points.bind_meshes[size_t(group.bind)])];
  const std::vector<glm::mat4> bind = world_matrices(scene.bones, mesh.bind_pose);
  glm::mat4 helper(1.0f);
  helper[3] = glm::vec4(group.centre, 1.0f);
  return local_pose(bind[size_t(group.parent)], helper);
}

// Re-lays one animation's frame-major poses for its new bone count.
void extend_animation(Animation& animation, const SkinSamples& samples, size_t first_frame,
                      const std::vector<const HelperGroup*>& groups) {
  const int old_count = animation.bone_count;
  const int frames = animation.frame_count();
  std::vector<BonePose> poses;
  poses.reserve(size_t(frames) * (size_t(old_count) + groups.size()));
  for (int f = 0; f < frames; ++f) {
    poses.insert(poses.end(), animation.poses.begin() + ptrdiff_t(f) * old_count,
                 animation.poses.begin() + ptrdiff_t(f + 1) * old_count);
    for (const HelperGroup* group : groups)
      poses.push_back(frame_pose(samples, *group, first_frame + size_t(f)));
  }
  animation.poses = std::move(poses);
  animation.bone_count = old_count + int(groups.size());
  animation.bone_present.resize(size_t(animation.bone_count), 1);
}

} // namespace

std::string helper_name(const std::string& parent, const std::string& other, int percent,
                        const std::vector<std::string>& taken) {
  const std::string base =
      ("helper_" + parent + "_" + other + "_" + std::to_string(percent)).substr(0, kMaxBoneName);
  if (!is_taken(taken, base)) return base;
  for (int n = 2;; ++n) {
    const std::string suffix = "_" + std::to_string(n);
    const std::string name = base.substr(0, kMaxBoneName - suffix.size()) + suffix;
    if (!is_taken(taken, name)) return name;
  }
}

std::vector<int> append_helper_bones(Scene& scene, const SkinSamples& samples,
                                     const std::vector<const HelperGroup*>& groups) {
  if (groups.empty()) return {};
  const size_t old_count = scene.bones.size();
  std::vector<std::string> taken;
  for (const Bone& bone : scene.bones) taken.push_back(bone.name);
  std::vector<Bone> helpers;
  std::vector<BonePose> bind_poses;
  for (const HelperGroup* group : groups) {
    const int percent = int(std::lround(group->parent_share * 100.0f));
    Bone bone;
    bone.name = helper_name(scene.bones[size_t(group->parent)].name,
                            scene.bones[size_t(group->other)].name, percent, taken);
    bone.parent = group->parent;
    bone.rest = frame_pose(samples, *group, 0);
    bone.helper = true;
    taken.push_back(bone.name);
    helpers.push_back(std::move(bone));
    bind_poses.push_back(bind_local_pose(scene, samples, *group));
  }
  for (size_t a = 0; a < scene.animations.size(); ++a)
    extend_animation(scene.animations[a], samples, samples.frames.first[a], groups);
  for (Mesh& mesh : scene.meshes)
    if (mesh.bind_pose.size() == old_count)
      mesh.bind_pose.insert(mesh.bind_pose.end(), bind_poses.begin(), bind_poses.end());
  std::vector<int> indices;
  for (Bone& bone : helpers) {
    indices.push_back(int(scene.bones.size()));
    scene.bones.push_back(std::move(bone));
  }
  return indices;
}

} // namespace gb

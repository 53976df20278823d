#include "exporters/gltf/gltf_steps.h"

#include "core/coordinates.h"
#include "core/math.h"

namespace gb::gltf {

PointChange point_change(const Scenes& scenes) {
  return PointChange{basis_change(scenes.source.coordinates.up, scenes.converted.coordinates.up),
                     scenes.options.scale / scenes.converted.coordinates.metres_per_unit};
}

glm::quat gltf_rotation(const glm::vec3& euler, UpAxis source_up) {
  glm::quat q = euler_to_quat(euler);
  // Z-up -> Y-up: (qx, qy, qz, qw) -> (qx, qz, -qy, qw), i.e. B q B^-1 for B = -90 deg about X.
  if (source_up == UpAxis::Z) q = glm::quat(q.w, q.x, q.z, -q.y);
  return glm::normalize(q);
}

NodePose node_pose(const BonePose& converted, const BonePose& source, UpAxis source_up) {
  return NodePose{converted.position, gltf_rotation(source.rotation, source_up)};
}

std::vector<NodePose> rest_node_poses(const Scenes& scenes) {
  std::vector<NodePose> poses;
  const auto& bones = scenes.converted.bones;
  poses.reserve(bones.size());
  for (size_t b = 0; b < bones.size(); ++b)
    poses.push_back(
        node_pose(bones[b].rest, scenes.source.bones[b].rest, scenes.source.coordinates.up));
  return poses;
}

std::vector<glm::mat4> node_world_matrices(const std::vector<Bone>& bones,
                                           const std::vector<NodePose>& poses) {
  std::vector<glm::mat4> world(bones.size());
  for (size_t i = 0; i < bones.size(); ++i) {
    glm::mat4 local = glm::mat4_cast(poses[i].rotation);
    local[3] = glm::vec4(poses[i].translation, 1.0f);
    int parent = bones[i].parent;
    // Same rule as core/math.h world_matrices: a parent that does not precede is no parent.
    world[i] = (parent >= 0 && size_t(parent) < i) ? world[size_t(parent)] * local : local;
  }
  return world;
}

std::vector<NodePose> bind_node_poses(const Scenes& scenes, int mesh) {
  const Mesh& converted = scenes.converted.meshes[size_t(mesh)];
  const Mesh& source = scenes.source.meshes[size_t(mesh)];
  if (converted.bind_pose.size() != scenes.converted.bones.size()) return rest_node_poses(scenes);
  std::vector<NodePose> poses;
  poses.reserve(converted.bind_pose.size());
  for (size_t b = 0; b < converted.bind_pose.size(); ++b)
    poses.push_back(
        node_pose(converted.bind_pose[b], source.bind_pose[b], scenes.source.coordinates.up));
  return poses;
}

} // namespace gb::gltf

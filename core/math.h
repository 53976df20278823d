// Rotation conventions of the Half-Life pipeline (coordinates.md §3): Euler (x, y, z) radians,
// R = Rz(z) * Ry(y) * Rx(x), quaternion qz * qy * qx. Bone matrices are parent * local.
#pragma once

#include "core/scene.h"

#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>

namespace gb {

glm::mat3 euler_to_matrix(const glm::vec3& euler);
glm::quat euler_to_quat(const glm::vec3& euler);
// Inverse of euler_to_matrix for a proper rotation; angles in [-pi, pi].
glm::vec3 matrix_to_euler(const glm::mat3& rotation);
glm::vec3 quat_to_euler(const glm::quat& rotation);

// Local [R | t] of a pose as a 4x4 matrix.
glm::mat4 pose_matrix(const BonePose& pose);

// Model-space matrices of every bone for per-bone local poses (parents precede children).
std::vector<glm::mat4> world_matrices(const std::vector<Bone>& bones,
                                      const std::vector<BonePose>& local_poses);
// Model-space matrices of the bones' rest poses.
std::vector<glm::mat4> rest_world_matrices(const std::vector<Bone>& bones);

// Wraps an angle into [-pi, pi), as studiomdl does.
float wrap_angle(float radians);

} // namespace gb

#include "core/math.h"

#include <algorithm>
#include <cmath>

namespace gb {

glm::mat3 euler_to_matrix(const glm::vec3& e) {
  const float sa = std::sin(e.x), ca = std::cos(e.x);
  const float sb = std::sin(e.y), cb = std::cos(e.y);
  const float sc = std::sin(e.z), cc = std::cos(e.z);
  glm::mat3 m; // glm is column-major: m[col][row]
  m[0][0] = cb * cc;
  m[0][1] = cb * sc;
  m[0][2] = -sb;
  m[1][0] = sa * sb * cc - ca * sc;
  m[1][1] = sa * sb * sc + ca * cc;
  m[1][2] = sa * cb;
  m[2][0] = ca * sb * cc + sa * sc;
  m[2][1] = ca * sb * sc - sa * cc;
  m[2][2] = ca * cb;
  return m;
}

glm::quat euler_to_quat(const glm::vec3& e) {
  const float sa = std::sin(e.x * 0.5f), ca = std::cos(e.x * 0.5f);
  const float sb = std::sin(e.y * 0.5f), cb = std::cos(e.y * 0.5f);
  const float sc = std::sin(e.z * 0.5f), cc = std::cos(e.z * 0.5f);
  glm::quat q;
  q.w = ca * cb * cc + sa * sb * sc;
  q.x = sa * cb * cc - ca * sb * sc;
  q.y = ca * sb * cc + sa * cb * sc;
  q.z = ca * cb * sc - sa * sb * cc;
  return q;
}

glm::vec3 matrix_to_euler(const glm::mat3& m) {
  // glm is column-major: m[col][row].
  const double m00 = m[0][0], m10 = m[0][1], m20 = m[0][2];
  const double m01 = m[1][0], m11 = m[1][1], m21 = m[1][2];
  const double m02 = m[2][0], m12 = m[2][1], m22 = m[2][2];
  // cos(b) from the first column keeps full precision near b = +-90 degrees, where asin does not.
  const double cb = std::hypot(m00, m10);
  const double b = std::atan2(-m20, cb);
  // Near gimbal lock a is ill-defined (its sine and cosine are both tiny and noisy), so take
  // it as 0 there; c is then solved from a, which reproduces the matrix whatever a is:
  // ca*m11 - sa*m12 = cos(c) and sa*m02 - ca*m01 = sin(c) for R = Rz(c) Ry(b) Rx(a).
  const double a = cb > 1e-6 ? std::atan2(m21, m22) : 0.0;
  const double sa = std::sin(a), ca = std::cos(a);
  const double c = std::atan2(sa * m02 - ca * m01, ca * m11 - sa * m12);
  return glm::vec3(float(a), float(b), float(c));
}

glm::vec3 quat_to_euler(const glm::quat& q) {
  return matrix_to_euler(glm::mat3_cast(q));
}

glm::mat4 pose_matrix(const BonePose& pose) {
  glm::mat4 m(euler_to_matrix(pose.rotation));
  m[3] = glm::vec4(pose.position, 1.0f);
  return m;
}

std::vector<glm::mat4> world_matrices(const std::vector<Bone>& bones,
                                      const std::vector<BonePose>& local_poses) {
  std::vector<glm::mat4> world(bones.size());
  for (size_t i = 0; i < bones.size(); ++i) {
    glm::mat4 local = pose_matrix(local_poses[i]);
    int parent = bones[i].parent;
    world[i] = (parent >= 0 && size_t(parent) < i) ? world[size_t(parent)] * local : local;
  }
  return world;
}

std::vector<glm::mat4> rest_world_matrices(const std::vector<Bone>& bones) {
  std::vector<BonePose> poses;
  poses.reserve(bones.size());
  for (const Bone& bone : bones) poses.push_back(bone.rest);
  return world_matrices(bones, poses);
}

float wrap_angle(float radians) {
  // Almost every angle a file holds is already in range or one turn off: answer those without
  // a division. std::remainder is exact and terminates for any other finite input.
  const double pi = 3.14159265358979323846, two_pi = 2 * pi;
  double a = radians;
  if (a >= -pi && a < pi) return radians;
  if (a >= pi && a < 3 * pi) return float(a - two_pi);
  if (a < -pi && a >= -3 * pi) return float(a + two_pi);
  a = std::remainder(a, two_pi); // in [-pi, pi]
  if (a >= pi) a -= two_pi;
  return float(a);
}

} // namespace gb

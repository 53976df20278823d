#include "core/coordinates.h"

#include "core/error.h"
#include "core/math.h"

#include <cmath>
#include <initializer_list>

#include <glm/common.hpp>
#include <glm/gtc/quaternion.hpp>

namespace gb {

namespace {

// One change of frame: a rotation (B) and a scale for lengths.
struct FrameChange {
  UpAxis from = UpAxis::Z;
  UpAxis to = UpAxis::Z;
  glm::mat3 basis{1.0f};
  double scale = 1.0; // double so that a unit round trip rounds once per direction
};

glm::vec3 change_point(const FrameChange& c, const glm::vec3& p) {
  return glm::vec3(glm::dvec3(c.basis * p) * c.scale);
}

glm::vec3 change_direction(const FrameChange& c, const glm::vec3& n) {
  return c.basis * n;
}

// B q B^-1 written as the table's component swizzle (exact: no arithmetic on the values).
glm::quat change_quat(const FrameChange& c, const glm::quat& q) {
  if (c.from == c.to) return q;
  glm::quat out = q;
  if (c.from == UpAxis::Z) { // (qx, qy, qz, qw) -> (qx, qz, -qy, qw)
    out.y = q.z;
    out.z = -q.y;
  } else { // (QX, QY, QZ, QW) -> (QX, -QZ, QY, QW)
    out.y = -q.z;
    out.z = q.y;
  }
  return out;
}

BonePose change_pose(const FrameChange& c, const BonePose& pose) {
  BonePose out;
  out.position = change_point(c, pose.position);
  out.rotation =
      c.from == c.to ? pose.rotation : quat_to_euler(change_quat(c, euler_to_quat(pose.rotation)));
  return out;
}

void change_poses(const FrameChange& c, std::vector<BonePose>& poses) {
  for (BonePose& pose : poses) pose = change_pose(c, pose);
}

void change_meshes(const FrameChange& c, std::vector<Mesh>& meshes) {
  for (Mesh& mesh : meshes) {
    change_poses(c, mesh.bind_pose);
    for (Triangle& triangle : mesh.triangles) {
      for (Vertex& v : triangle.corners) {
        v.position = change_point(c, v.position);
        v.normal = change_direction(c, v.normal);
      }
    }
  }
}

// An axis-aligned box under a signed axis permutation stays axis-aligned: re-sort per axis.
void change_box(const FrameChange& c, glm::vec3& min, glm::vec3& max) {
  glm::vec3 a = change_point(c, min), b = change_point(c, max);
  min = glm::min(a, b);
  max = glm::max(a, b);
}

void change_game_data(const FrameChange& c, GameData& game) {
  for (Attachment& attachment : game.attachments)
    attachment.origin = change_point(c, attachment.origin);
  for (Hitbox& hitbox : game.hitboxes) change_box(c, hitbox.min, hitbox.max);
  game.eye_position = change_point(c, game.eye_position);
  for (Sequence& sequence : game.sequences) {
    sequence.origin = change_point(c, sequence.origin);
    sequence.linear_movement = glm::vec3(glm::dvec3(sequence.linear_movement) * c.scale);
  }
  // Engine-axis boxes (and linear movement above): units only.
  for (glm::vec3* corner : {&game.bbox_min, &game.bbox_max, &game.cbox_min, &game.cbox_max})
    *corner = glm::vec3(glm::dvec3(*corner) * c.scale);
}

void check_unit(double metres_per_unit, const char* which) {
  if (!(metres_per_unit > 0.0) || !std::isfinite(metres_per_unit))
    fail_in_file("coordinates", std::string(which) + " metres per unit " +
                                    std::to_string(metres_per_unit) + " is not a positive number");
}

} // namespace

glm::mat3 basis_change(UpAxis from, UpAxis to) {
  if (from == to) return glm::mat3(1.0f);
  glm::mat3 m(0.0f);       // glm is column-major: m[col][row]
  if (from == UpAxis::Z) { // (x, y, z) -> (x, z, -y)
    m[0][0] = 1.0f;
    m[2][1] = 1.0f;
    m[1][2] = -1.0f;
  } else { // (X, Y, Z) -> (X, -Z, Y)
    m[0][0] = 1.0f;
    m[2][1] = -1.0f;
    m[1][2] = 1.0f;
  }
  return m;
}

void convert_coordinates(Scene& scene, const CoordinateSystem& target) {
  check_unit(scene.coordinates.metres_per_unit, "scene");
  check_unit(target.metres_per_unit, "target");
  FrameChange c;
  c.from = scene.coordinates.up;
  c.to = target.up;
  c.basis = basis_change(c.from, c.to);
  c.scale = scene.coordinates.metres_per_unit / target.metres_per_unit;
  for (Bone& bone : scene.bones) bone.rest = change_pose(c, bone.rest);
  change_meshes(c, scene.meshes);
  for (Animation& animation : scene.animations) change_poses(c, animation.poses);
  change_game_data(c, scene.game);
  scene.coordinates = target;
}

} // namespace gb

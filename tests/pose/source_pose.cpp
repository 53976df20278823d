#include "tests/pose/source_pose.h"

#include "core/math.h"

#include <algorithm>
#include <cmath>

namespace gb::test {

static std::vector<BonePose> scaled(std::vector<BonePose> poses, float scale) {
  for (BonePose& pose : poses) pose.position *= scale;
  return poses;
}

std::vector<SourceCorner> source_corners(const Scene& scene, const BodyModel& model) {
  std::vector<SourceCorner> corners;
  if (model.mesh < 0) return corners;
  const Mesh& mesh = scene.meshes[size_t(model.mesh)];
  std::vector<glm::mat4> bind = world_matrices(scene.bones, scaled(mesh.bind_pose, model.scale));
  for (const Triangle& triangle : mesh.triangles) {
    for (const Vertex& vertex : triangle.corners) {
      glm::vec4 local =
          glm::inverse(bind[size_t(vertex.bone)]) * glm::vec4(vertex.position * model.scale, 1.0f);
      corners.push_back({scene.bones[size_t(vertex.bone)].name, vertex.bone, glm::vec3(local)});
    }
  }
  return corners;
}

static const Animation& blend_animation(const Scene& scene, const Sequence& sequence, int blend) {
  return scene.animations[size_t(sequence.blends[size_t(blend)])];
}

static int first_time(const Animation& animation, const Sequence& sequence) {
  return std::max(animation.first_frame, sequence.frame_start);
}

int source_frame_count(const Scene& scene, const Sequence& sequence) {
  const Animation& animation = blend_animation(scene, sequence, 0);
  int last = std::min(animation.first_frame + animation.frame_count() - 1, sequence.frame_end);
  return last - first_time(animation, sequence) + 1;
}

// Local poses of one SMD frame with the root turn, origin and scale of the sequence.
static std::vector<BonePose> turned_frame(const Scene& scene, const Sequence& sequence, int blend,
                                          int frame, float body_scale) {
  const Animation& animation = blend_animation(scene, sequence, blend);
  const int index = first_time(animation, sequence) - animation.first_frame + frame;
  const float turn = glm::radians(90.0f + sequence.rotate_degrees);
  std::vector<BonePose> poses(scene.bones.size());
  for (size_t b = 0; b < scene.bones.size(); ++b) {
    if (!animation.bone_present[b]) {
      poses[b] = scene.bones[b].rest;
      poses[b].position *= body_scale;
      continue;
    }
    BonePose pose = animation.pose(index, int(b));
    if (scene.bones[b].parent < 0) {
      glm::vec3 p = pose.position - sequence.origin;
      pose.position = glm::vec3(std::cos(turn) * p.x - std::sin(turn) * p.y,
                                std::sin(turn) * p.x + std::cos(turn) * p.y, p.z);
      pose.rotation.z += turn;
    }
    pose.position *= sequence.scale;
    poses[b] = pose;
  }
  return poses;
}

// LX/LY/LZ: bone 0 of blend 0 travels first -> last frame; that travel is removed linearly.
static glm::vec3 linear_travel(const Scene& scene, const Sequence& sequence, int frames) {
  glm::vec3 travel(0.0f);
  if (frames < 2) return travel;
  glm::vec3 a = turned_frame(scene, sequence, 0, 0, 1.0f)[0].position;
  glm::vec3 b = turned_frame(scene, sequence, 0, frames - 1, 1.0f)[0].position;
  if (sequence.motion & kMotionLX) travel.x = b.x - a.x;
  if (sequence.motion & kMotionLY) travel.y = b.y - a.y;
  if (sequence.motion & kMotionLZ) travel.z = b.z - a.z;
  return travel;
}

std::vector<glm::mat4> source_bone_matrices(const Scene& scene, const Sequence& sequence, int blend,
                                            int frame, float body_scale) {
  const int frames = source_frame_count(scene, sequence);
  std::vector<BonePose> poses = turned_frame(scene, sequence, blend, frame, body_scale);
  std::vector<BonePose> first = turned_frame(scene, sequence, blend, 0, body_scale);
  const glm::vec3 travel = linear_travel(scene, sequence, frames);
  const uint32_t linear = sequence.motion & (kMotionLX | kMotionLY | kMotionLZ);
  for (size_t b = 0; b < poses.size(); ++b) {
    if (sequence.loop && frame == frames - 1) { // loop fix-up: the last frame repeats frame 0
      poses[b].rotation = first[b].rotation;
      if (!(linear & kMotionLX)) poses[b].position.x = first[b].position.x;
      if (!(linear & kMotionLY)) poses[b].position.y = first[b].position.y;
      if (!(linear & kMotionLZ)) poses[b].position.z = first[b].position.z;
    }
    if (scene.bones[b].parent >= 0) continue;
    if (frames > 1) poses[b].position -= travel * (float(frame) / float(frames - 1));
    if (sequence.motion & kMotionXR) poses[b].rotation.x = first[b].rotation.x;
    if (sequence.motion & kMotionYR) poses[b].rotation.y = first[b].rotation.y;
    if (sequence.motion & kMotionZR) poses[b].rotation.z = first[b].rotation.z;
  }
  return world_matrices(scene.bones, poses);
}

} // namespace gb::test

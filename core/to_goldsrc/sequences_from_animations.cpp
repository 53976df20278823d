#include "core/to_goldsrc/sequences_from_animations.h"

#include "core/math.h"
#include "core/to_goldsrc/root_motion.h"
#include "core/to_goldsrc/safe_names.h"

#include <cmath>

#include <glm/geometric.hpp>

namespace gb {
namespace {

constexpr size_t kMaxSequenceName = 31; // mstudioseqdesc_t::label is char[32]
constexpr float kLoopDegrees = 1.0f;
constexpr float kLoopDistance = 0.1f;

const BonePose& pose_at(const Scene& scene, const Animation& animation, int frame, int bone) {
  const bool present = size_t(bone) < animation.bone_present.size()
                           ? animation.bone_present[size_t(bone)] != 0
                           : true;
  return present ? animation.pose(frame, bone) : scene.bones[size_t(bone)].rest;
}

// Angle between two Euler rotations, in degrees.
float degrees_between(const glm::vec3& a, const glm::vec3& b) {
  const float dot = std::fabs(glm::dot(euler_to_quat(a), euler_to_quat(b)));
  return glm::degrees(2.0f * std::acos(std::min(1.0f, dot)));
}

Animation rest_animation(const Scene& scene) {
  Animation idle;
  idle.name = "idle";
  idle.bone_count = int(scene.bones.size());
  idle.bone_present.assign(scene.bones.size(), 1);
  for (const Bone& bone : scene.bones) idle.poses.push_back(bone.rest);
  return idle;
}

} // namespace

bool animation_loops(const Scene& scene, const Animation& animation) {
  const int frames = animation.frame_count();
  if (frames < 2 || animation.bone_count != int(scene.bones.size())) return false;
  for (int b = 0; b < animation.bone_count; ++b) {
    const BonePose& first = pose_at(scene, animation, 0, b);
    const BonePose& last = pose_at(scene, animation, frames - 1, b);
    if (degrees_between(first.rotation, last.rotation) > kLoopDegrees) return false;
    const bool root = scene.bones[size_t(b)].parent < 0;
    if (!root && glm::distance(first.position, last.position) > kLoopDistance) return false;
  }
  return true;
}

void pose_every_bone(Scene& scene) {
  for (Animation& animation : scene.animations) {
    if (animation.bone_count != int(scene.bones.size())) continue;
    for (int b = 0; b < animation.bone_count; ++b) {
      if (size_t(b) < animation.bone_present.size() && animation.bone_present[size_t(b)]) continue;
      for (int f = 0; f < animation.frame_count(); ++f)
        animation.pose(f, b) = scene.bones[size_t(b)].rest;
    }
    animation.bone_present.assign(scene.bones.size(), 1);
  }
}

void add_sequences_for_animations(Scene& scene, std::vector<std::string>* report,
                                  MotionMode motion) {
  // A scene without bones (a texture-only model) has nothing a sequence could pose.
  if (!scene.game.sequences.empty() || scene.bones.empty()) return;
  if (scene.animations.empty()) {
    scene.animations.push_back(rest_animation(scene));
    if (report) report->push_back("no animations: sequence \"idle\" holds the rest pose");
  }
  std::vector<std::string> names;
  for (const Animation& animation : scene.animations)
    names.push_back(safe_name(animation.name, kMaxSequenceName, "sequence"));
  make_names_unique(names, kMaxSequenceName);
  for (size_t i = 0; i < scene.animations.size(); ++i) {
    Animation& animation = scene.animations[i];
    Sequence sequence;
    sequence.name = names[i];
    sequence.blends = {int(i)};
    sequence.fps = animation.fps;
    std::vector<std::string> motion_line;
    choose_root_motion(scene, animation, animation_loops(scene, animation), motion, sequence,
                       &motion_line);
    if (report) {
      report->push_back("sequence \"" + sequence.name + "\" from animation \"" + animation.name +
                        "\": " + std::to_string(animation.frame_count()) + " frames at " +
                        std::to_string(int(std::lround(animation.fps))) + " fps" +
                        (sequence.loop ? ", loops" : ""));
      report->insert(report->end(), motion_line.begin(), motion_line.end());
    }
    scene.game.sequences.push_back(std::move(sequence));
  }
}

} // namespace gb

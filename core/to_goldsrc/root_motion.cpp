#include "core/to_goldsrc/root_motion.h"

#include "core/error.h"

#include <cmath>
#include <cstdio>

#include <glm/geometric.hpp>

namespace gb {
namespace {

int first_root(const Scene& scene) {
  for (size_t b = 0; b < scene.bones.size(); ++b)
    if (scene.bones[b].parent < 0) return int(b);
  return -1;
}

// Which of the SMD axes travel: x and y together (horizontal), z alone (a climb or a fall).
glm::bvec3 travelling_axes(const glm::vec3& travel) {
  const bool horizontal = std::hypot(travel.x, travel.y) > kMinRootTravel;
  return {horizontal, horizontal, std::fabs(travel.z) > kMinRootTravel};
}

// SMD axes -> engine axes, the compiler's 90 degree root turn: (x, y, z) -> (-y, x, z).
glm::vec3 engine_axes(const glm::vec3& smd) {
  return {-smd.y, smd.x, smd.z};
}

std::string direction_of(const glm::vec3& engine) {
  int axis = 0;
  for (int a = 1; a < 3; ++a)
    if (std::fabs(engine[a]) > std::fabs(engine[axis])) axis = a;
  return std::string(engine[axis] < 0 ? "-" : "+") + "XYZ"[axis];
}

// `sequence "walk": travel 47.2 units along +X extracted as LX LY (47.2 units/s)`; what was
// not extracted says so after the speed.
std::string travel_text(const Sequence& sequence, const Animation& animation,
                        const glm::vec3& engine, const std::string& what, bool extracted) {
  const float seconds = float(animation.frame_count() - 1) / animation.fps;
  char travel[160], speed[64];
  std::snprintf(travel, sizeof travel, "sequence \"%s\": travel %.1f units along %s",
                sequence.name.c_str(), double(glm::length(engine)), direction_of(engine).c_str());
  std::snprintf(speed, sizeof speed, "(%.1f units/s)", double(glm::length(engine) / seconds));
  return extracted ? std::string(travel) + " " + what + " " + speed
                   : std::string(travel) + " " + speed + ", " + what;
}

std::string flag_names(uint32_t motion) {
  std::string names;
  if (motion & kMotionLX) names += " LX";
  if (motion & kMotionLY) names += " LY";
  if (motion & kMotionLZ) names += " LZ";
  return names.empty() ? names : names.substr(1);
}

void remove_travel(const Scene& scene, Animation& animation, const glm::vec3& travel) {
  const int frames = animation.frame_count();
  for (int f = 0; f < frames; ++f)
    for (int b = 0; b < animation.bone_count; ++b)
      if (scene.bones[size_t(b)].parent < 0)
        animation.pose(f, b).position -= travel * (float(f) / float(frames - 1));
}

} // namespace

MotionMode parse_motion_mode(const std::string& name) {
  if (name == "auto") return MotionMode::Auto;
  if (name == "keep") return MotionMode::Keep;
  if (name == "none") return MotionMode::None;
  fail_in_file("--motion", "unknown value '" + name + "' (use auto, keep or none)");
}

glm::vec3 root_travel(const Scene& scene, const Animation& animation) {
  const int root = first_root(scene);
  const int frames = animation.frame_count();
  if (root < 0 || frames < 2 || animation.bone_count != int(scene.bones.size()))
    return glm::vec3(0.0f);
  return animation.pose(frames - 1, root).position - animation.pose(0, root).position;
}

void choose_root_motion(const Scene& scene, Animation& animation, bool loops, MotionMode mode,
                        Sequence& sequence, std::vector<std::string>* report) {
  const glm::vec3 smd = root_travel(scene, animation);
  const glm::bvec3 axes = travelling_axes(smd);
  sequence.loop = loops;
  if (!glm::any(axes)) return;
  glm::vec3 moved = smd;
  for (int a = 0; a < 3; ++a)
    if (!axes[a]) moved[a] = 0.0f;
  const glm::vec3 engine = engine_axes(moved);
  std::string line;
  if (mode == MotionMode::None) {
    remove_travel(scene, animation, moved);
    line = travel_text(sequence, animation, engine, "removed (--motion none)", false);
  } else if (!loops) {
    line = travel_text(sequence, animation, engine, "kept in the frames: the clip does not loop",
                       false);
  } else if (mode == MotionMode::Keep) {
    sequence.loop = false; // a loop would snap the travelling last frame back onto the first
    line = travel_text(sequence, animation, engine, "kept in the frames (--motion keep), no loop",
                       false);
  } else {
    // studiomdl's LX/LY take the engine's X and Y; SMD x/y map onto engine y/x.
    if (axes.x || axes.y) sequence.motion |= kMotionLX | kMotionLY;
    if (axes.z) sequence.motion |= kMotionLZ;
    line = travel_text(sequence, animation, engine, "extracted as " + flag_names(sequence.motion),
                       true);
  }
  if (report) report->push_back(line);
}

} // namespace gb

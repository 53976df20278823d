// Camera framing: the orthographic view that holds every vertex of the shown submodels over
// all frames of the sequence, so that a walk (or a swinging arm) stays inside the picture.
#include "exporters/render/posing.h"

#include "core/error.h"
#include "formats/mdl/pose.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

namespace gb::render {

View named_view(const std::string& name) {
  if (name == "front") return View{0.0f, 0.0f};
  if (name == "side") return View{90.0f, 0.0f};
  if (name == "top") return View{0.0f, 90.0f};
  if (name == "three-quarter") return View{45.0f, 20.0f};
  fail_in_file(name, "unknown view (use front, side, top or three-quarter)");
}

namespace {

Camera oriented(const View& view, int width, int height) {
  const float yaw = glm::radians(view.yaw_degrees);
  const float pitch = glm::radians(std::clamp(view.pitch_degrees, -90.0f, 90.0f));
  Camera camera;
  camera.width = width;
  camera.height = height;
  camera.toward =
      glm::vec3(std::cos(pitch) * std::cos(yaw), std::cos(pitch) * std::sin(yaw), std::sin(pitch));
  // Right stays horizontal, so that a top view keeps the model's left on the right.
  camera.right = glm::vec3(-std::sin(yaw), std::cos(yaw), 0.0f);
  camera.up = glm::cross(camera.toward, camera.right);
  return camera;
}

} // namespace

Camera frame_camera(const compiled::Model& model, const PoseChoice& pose, const View& view,
                    int width, int height) {
  Camera camera = oriented(view, width, height);
  float lo_x = std::numeric_limits<float>::max(), hi_x = -lo_x, lo_y = lo_x, hi_y = -lo_x;
  float lo_z = lo_x, hi_z = -lo_x;
  const bool bind = shows_bind_pose(model, pose);
  const std::vector<const compiled::SubModel*> subs = chosen_submodels(model, pose.body);
  for (const std::vector<BonePose>& frame : pose_frames(model, pose, true)) {
    const std::vector<glm::mat4> bones = posed_bones(model, frame, bind);
    for (const compiled::SubModel* sub : subs)
      for (const glm::vec3& p : mdl::posed_vertices(*sub, bones)) {
        const float x = glm::dot(p, camera.right), y = glm::dot(p, camera.up);
        const float z = glm::dot(p, camera.toward);
        lo_x = std::min(lo_x, x), hi_x = std::max(hi_x, x);
        lo_y = std::min(lo_y, y), hi_y = std::max(hi_y, y);
        lo_z = std::min(lo_z, z), hi_z = std::max(hi_z, z);
      }
  }
  if (lo_x > hi_x) lo_x = hi_x = lo_y = hi_y = lo_z = hi_z = 0.0f; // nothing to draw
  camera.centre = camera.right * ((lo_x + hi_x) * 0.5f) + camera.up * ((lo_y + hi_y) * 0.5f) +
                  camera.toward * ((lo_z + hi_z) * 0.5f);
  // 5% of margin on each side of the longer extent; a point-sized model still gets a scale.
  const float extent_x = std::max(hi_x - lo_x, 1e-3f), extent_y = std::max(hi_y - lo_y, 1e-3f);
  camera.pixels_per_unit = 0.9f * std::min(float(width) / extent_x, float(height) / extent_y);
  return camera;
}

} // namespace gb::render

// The model's triangles in one pose: what the engine draws for a sequence frame, a skin
// family and a bodygroup value.
#pragma once

#include "core/scene.h"
#include "exporters/render/render.h"

#include <array>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace gb::render {

struct PosedTriangle {
  std::array<glm::vec3, 3> positions; // model space, counter-clockwise seen from the front
  std::array<glm::vec3, 3> normals;
  std::array<glm::vec2, 3> texels; // s, t in texels of the texture
  int texture = -1;                // index into Model::textures, -1 = none (missing T.mdl)
};

// The bind pose is drawn when asked for and for a model without sequences.
inline bool shows_bind_pose(const compiled::Model& model, const PoseChoice& pose) {
  return pose.bind || model.sequences.empty();
}

// The submodel shown of each body part for bodygroup value `body`.
std::vector<const compiled::SubModel*> chosen_submodels(const compiled::Model& model, int body);

// Local bone poses of every frame to frame: one entry per frame (the bind pose: one entry).
std::vector<std::vector<BonePose>> pose_frames(const compiled::Model& model, const PoseChoice& pose,
                                               bool every_frame);

// Model-space bone matrices of a local pose; the bind pose is turned by 90 degrees about Z so
// that it faces the engine's +X, as the sequences' root poses do.
std::vector<glm::mat4> posed_bones(const compiled::Model& model, const std::vector<BonePose>& local,
                                   bool bind);

std::vector<PosedTriangle> posed_triangles(const compiled::Model& model, const PoseChoice& pose);

} // namespace gb::render

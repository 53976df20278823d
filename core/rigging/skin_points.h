// The distinct skinned points of a scene: the triangle corners of one mesh that share a
// position, skin weights and bone are one point (a vertex shared by several triangles is
// measured and rebound once). Corners with empty weights are rigid already and are left out.
#pragma once

#include "core/scene.h"

#include <cstdint>
#include <vector>

namespace gb {

struct CornerRef {
  uint32_t mesh = 0;
  uint32_t triangle = 0;
  uint32_t corner = 0;
};

struct SkinPoint {
  int bind = 0; // index into SkinPoints::bind_meshes: meshes with equal bind poses share one
  glm::vec3 position{0.0f};        // in that bind pose
  std::vector<BoneWeight> weights; // positive weights only, normalised to sum 1
  int bone = 0;                    // the bone the corners are bound to now
  std::vector<CornerRef> corners;
};

struct SkinPoints {
  std::vector<int> bind_meshes; // per distinct bind pose: the first mesh that has it
  std::vector<SkinPoint> points;
};

// Throws gb::Error naming the mesh when a bind pose does not cover every bone or a corner names
// a bone the scene does not have.
SkinPoints skin_points(const Scene& scene);

// Binds every corner of points[i] to bones[i].
void bind_points(Scene& scene, const SkinPoints& points, const std::vector<int>& bones);

} // namespace gb

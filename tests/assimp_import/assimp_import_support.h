// Helpers of the Assimp import tests: what a scene holds, posing its vertices through their
// weights, and Assimp's own skinning of a file (independently of the reader under test).
#pragma once

#include "core/scene.h"

#include <filesystem>
#include <string>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

namespace gb::test {

size_t triangle_count(const Scene& scene);

struct Extents {
  glm::vec3 min{0.0f}, max{0.0f};
  glm::vec3 size() const { return max - min; }
};
Extents extents(const std::vector<glm::vec3>& points);
// Every triangle corner of the scene, as stored (bind pose, model space).
std::vector<glm::vec3> corner_positions(const Scene& scene);

// Position of a scene vertex posed through its weights: sum w * W_pose(bone) * W_bind(bone)^-1 * v.
// `animation` null: every bone at its rest pose.
glm::vec3 pose_vertex(const Scene& scene, const Mesh& mesh, const Vertex& v,
                      const Animation* animation, int frame);
// Every corner of every mesh posed so.
std::vector<glm::vec3> posed_corners(const Scene& scene, const Animation* animation, int frame);

// Assimp's linear blend skinning of every vertex of every skinned mesh of `file`, with the
// node transforms of animation `animation` at its first key (`last` = false) or last key
// (true), or at rest (`animation` < 0): sum w * NodeWorld(bone) * mOffsetMatrix * v, then
// `axes` (scene = axes * file, a signed permutation given as three file axes for scene X, Y,
// Z: 0 = +X, 1 = +Y, 2 = +Z, 3 = -X, 4 = -Y, 5 = -Z) and `metres_per_unit`.
struct FileFrame {
  int x = 0, y = 1, z = 2;
  double metres_per_unit = 1.0;
};
std::vector<glm::vec3> assimp_skinned(const std::filesystem::path& file, int animation, bool last,
                                      const FileFrame& frame);

// Largest distance from a point of `a` to its nearest point of `b`.
double farthest_nearest(const std::vector<glm::vec3>& a, const std::vector<glm::vec3>& b);

} // namespace gb::test

namespace gb::test {

// The scene invariants every importer keeps: parents before children, unique bone names, one
// bind pose entry per bone, indices in range, weights normalised heaviest first with
// Vertex::bone the heaviest, unit normals, animation arrays sized to the skeleton, RGBA8 images.
void expect_valid_scene(const Scene& scene, const std::string& what);

} // namespace gb::test

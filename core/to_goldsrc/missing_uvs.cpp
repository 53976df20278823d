#include "core/to_goldsrc/missing_uvs.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace gb {
namespace {

struct Bounds {
  glm::vec3 min{INFINITY}, max{-INFINITY};
};

Bounds bounds_of(const Mesh& mesh) {
  Bounds b;
  for (const Triangle& t : mesh.triangles)
    for (const Vertex& v : t.corners) {
      b.min = glm::min(b.min, v.position);
      b.max = glm::max(b.max, v.position);
    }
  return b;
}

// The two axes of the plane a face normal is closest to, in an order that keeps the image
// upright on side faces (Z is up in Half-Life space).
std::pair<int, int> projection_axes(const glm::vec3& normal) {
  const glm::vec3 a = glm::abs(normal);
  if (a.z >= a.x && a.z >= a.y) return {0, 1}; // top/bottom: x, y
  if (a.x >= a.y) return {1, 2};               // +-X sides: y, z
  return {0, 2};                               // +-Y sides: x, z
}

void project_triangle(Triangle& t, const Bounds& b, float extent) {
  const glm::vec3 face = glm::cross(t.corners[1].position - t.corners[0].position,
                                    t.corners[2].position - t.corners[0].position);
  const auto [u_axis, v_axis] = projection_axes(face);
  for (Vertex& v : t.corners)
    v.uv = {(v.position[u_axis] - b.min[u_axis]) / extent,
            (v.position[v_axis] - b.min[v_axis]) / extent};
}

} // namespace

bool mesh_lacks_uvs(const Mesh& mesh) {
  if (mesh.triangles.empty()) return false;
  const glm::vec2 first = mesh.triangles[0].corners[0].uv;
  for (const Triangle& t : mesh.triangles)
    for (const Vertex& v : t.corners)
      if (v.uv != first) return false;
  return true;
}

// Every triangle vertex-coloured on an untextured material: bake_vertex_colors (run next)
// points its uvs at its colour's palette block, so a projection would be thrown away.
static bool gets_palette_uvs(const Scene& scene, const Mesh& mesh) {
  for (const Triangle& t : mesh.triangles) {
    const bool textured = t.material >= 0 && size_t(t.material) < scene.materials.size() &&
                          scene.materials[size_t(t.material)].image >= 0;
    if (!t.vertex_colored || textured) return false;
  }
  return true;
}

void make_missing_uvs(Scene& scene, std::vector<std::string>* report) {
  for (Mesh& mesh : scene.meshes) {
    if (!mesh_lacks_uvs(mesh) || gets_palette_uvs(scene, mesh)) continue;
    const Bounds b = bounds_of(mesh);
    const glm::vec3 size = b.max - b.min;
    const float extent = std::max({size.x, size.y, size.z, 1e-6f});
    for (Triangle& t : mesh.triangles) project_triangle(t, b, extent);
    if (report)
      report->push_back("mesh \"" + mesh.name +
                        "\" has no texture coordinates: box-projected onto its bounds");
  }
}

} // namespace gb

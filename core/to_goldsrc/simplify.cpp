#include "core/to_goldsrc/simplify.h"

#include <meshoptimizer.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <unordered_map>

namespace gb {
namespace {

template <typename T> void append_bytes(std::string& key, const T& value) {
  key.append(reinterpret_cast<const char*>(&value), sizeof value);
}

// Every attribute of a corner, so that only identical corners become one vertex.
std::string corner_key(const Triangle& t, const Vertex& v) {
  std::string key;
  append_bytes(key, t.material);
  append_bytes(key, t.vertex_colored);
  append_bytes(key, v.position);
  append_bytes(key, v.normal);
  append_bytes(key, v.uv);
  append_bytes(key, v.bone);
  append_bytes(key, v.color);
  for (const BoneWeight& w : v.weights) {
    append_bytes(key, w.bone);
    append_bytes(key, w.weight);
  }
  return key;
}

struct IndexedMesh {
  std::vector<Vertex> vertices;
  std::vector<int> materials; // per vertex
  std::vector<bool> colored;  // per vertex
  std::vector<unsigned> indices;
  std::vector<float> positions; // x y z per vertex, for meshoptimizer
};

IndexedMesh index_corners(const Mesh& mesh) {
  IndexedMesh out;
  std::unordered_map<std::string, unsigned> seen;
  for (const Triangle& t : mesh.triangles)
    for (const Vertex& v : t.corners) {
      auto [it, added] = seen.try_emplace(corner_key(t, v), unsigned(out.vertices.size()));
      if (added) {
        out.vertices.push_back(v);
        out.materials.push_back(t.material);
        out.colored.push_back(t.vertex_colored);
        out.positions.insert(out.positions.end(), {v.position.x, v.position.y, v.position.z});
      }
      out.indices.push_back(it->second);
    }
  return out;
}

} // namespace

SimplifyResult simplify_mesh(Mesh& mesh, size_t target_triangles) {
  SimplifyResult result;
  result.triangles_before = result.triangles_after = mesh.triangles.size();
  if (mesh.triangles.size() <= target_triangles) return result;
  const IndexedMesh in = index_corners(mesh);
  std::vector<unsigned> kept(in.indices.size());
  float relative_error = 0.0f;
  // A target error of 1 (the whole extent) lets the triangle count decide where to stop.
  const size_t count = meshopt_simplify(
      kept.data(), in.indices.data(), in.indices.size(), in.positions.data(), in.vertices.size(),
      sizeof(float) * 3, target_triangles * 3, 1.0f, meshopt_SimplifyLockBorder, &relative_error);
  std::vector<Triangle> triangles;
  triangles.reserve(count / 3);
  for (size_t i = 0; i + 2 < count; i += 3) {
    Triangle t;
    t.material = in.materials[kept[i]];
    t.vertex_colored = in.colored[kept[i]];
    for (size_t c = 0; c < 3; ++c) t.corners[c] = in.vertices[kept[i + c]];
    triangles.push_back(std::move(t));
  }
  mesh.triangles = std::move(triangles);
  result.triangles_after = mesh.triangles.size();
  result.error = relative_error *
                 meshopt_simplifyScale(in.positions.data(), in.vertices.size(), sizeof(float) * 3);
  return result;
}

size_t default_max_triangles(const EngineLimits& limits) {
  return size_t(limits.body_parts) * size_t(std::min(limits.triangles, limits.vertices / 3));
}

void simplify_to_budget(Scene& scene, size_t max_triangles, std::vector<std::string>* report) {
  size_t total = 0;
  for (const Mesh& mesh : scene.meshes) total += mesh.triangles.size();
  if (total <= max_triangles) return;
  for (Mesh& mesh : scene.meshes) {
    if (mesh.triangles.empty()) continue;
    const size_t share = std::max<size_t>(
        1, size_t(double(mesh.triangles.size()) * double(max_triangles) / double(total)));
    const SimplifyResult r = simplify_mesh(mesh, share);
    if (!report || r.triangles_after == r.triangles_before) continue;
    char text[256];
    std::snprintf(text, sizeof text,
                  "simplified from %zu to %zu triangles (its share of %zu), meshoptimizer "
                  "error %.4f units",
                  r.triangles_before, r.triangles_after, max_triangles, double(r.error));
    report->push_back("mesh \"" + mesh.name + "\" " + text);
  }
}

} // namespace gb

#include "core/rigging/skin_points.h"

#include "core/error.h"

#include <algorithm>
#include <bit>
#include <map>

namespace gb {
namespace {

[[noreturn]] void fail_mesh(const Mesh& mesh, const std::string& what) {
  fail_in_file("mesh '" + mesh.name + "'", what);
}

void check_bone(const Mesh& mesh, int bone, size_t bone_count) {
  if (bone < 0 || size_t(bone) >= bone_count)
    fail_mesh(mesh,
              "a vertex names bone " + std::to_string(bone) + " of " + std::to_string(bone_count));
}

// Weights as the source skinning uses them: positive ones, one per bone (a bone listed twice
// gets the sum), scaled to sum 1 (SMD links need not sum to 1; glTF's already do). Empty when
// nothing positive is left.
std::vector<BoneWeight> normalised_weights(const Mesh& mesh, const Vertex& vertex,
                                           size_t bone_count) {
  std::vector<BoneWeight> weights;
  double total = 0.0;
  for (const BoneWeight& w : vertex.weights) {
    check_bone(mesh, w.bone, bone_count);
    if (!(w.weight > 0.0f)) continue;
    total += w.weight;
    auto same = std::find_if(weights.begin(), weights.end(),
                             [&](const BoneWeight& other) { return other.bone == w.bone; });
    if (same == weights.end())
      weights.push_back(w);
    else
      same->weight += w.weight;
  }
  for (BoneWeight& w : weights) w.weight = float(w.weight / total);
  return weights;
}

// Exact identity of a point inside one mesh: position, bone and weights, bit for bit.
std::vector<uint32_t> point_key(const Vertex& vertex) {
  std::vector<uint32_t> key = {std::bit_cast<uint32_t>(vertex.position.x),
                               std::bit_cast<uint32_t>(vertex.position.y),
                               std::bit_cast<uint32_t>(vertex.position.z), uint32_t(vertex.bone)};
  for (const BoneWeight& w : vertex.weights) {
    key.push_back(uint32_t(w.bone));
    key.push_back(std::bit_cast<uint32_t>(w.weight));
  }
  return key;
}

int bind_index(const Scene& scene, SkinPoints& out, size_t mesh) {
  for (size_t i = 0; i < out.bind_meshes.size(); ++i)
    if (scene.meshes[size_t(out.bind_meshes[i])].bind_pose == scene.meshes[mesh].bind_pose)
      return int(i);
  out.bind_meshes.push_back(int(mesh));
  return int(out.bind_meshes.size() - 1);
}

void add_mesh_points(const Scene& scene, size_t m, SkinPoints& out) {
  const Mesh& mesh = scene.meshes[m];
  const size_t bone_count = scene.bones.size();
  std::map<std::vector<uint32_t>, size_t> seen;
  int bind = -1;
  for (size_t t = 0; t < mesh.triangles.size(); ++t) {
    for (uint32_t c = 0; c < 3; ++c) {
      const Vertex& vertex = mesh.triangles[t].corners[c];
      check_bone(mesh, vertex.bone, bone_count);
      if (vertex.weights.empty()) continue;
      if (bind < 0) {
        if (mesh.bind_pose.size() != bone_count)
          fail_mesh(mesh, "its bind pose has " + std::to_string(mesh.bind_pose.size()) +
                              " bones, the scene " + std::to_string(bone_count));
        bind = bind_index(scene, out, m);
      }
      const CornerRef ref{uint32_t(m), uint32_t(t), c};
      auto [it, fresh] = seen.try_emplace(point_key(vertex), out.points.size());
      if (!fresh) {
        out.points[it->second].corners.push_back(ref);
        continue;
      }
      std::vector<BoneWeight> weights = normalised_weights(mesh, vertex, bone_count);
      if (weights.empty()) {
        seen.erase(it); // no usable weight: rigid like an unweighted corner
        continue;
      }
      out.points.push_back(
          SkinPoint{bind, vertex.position, std::move(weights), vertex.bone, {ref}});
    }
  }
}

} // namespace

SkinPoints skin_points(const Scene& scene) {
  SkinPoints out;
  for (size_t m = 0; m < scene.meshes.size(); ++m) add_mesh_points(scene, m, out);
  return out;
}

void bind_points(Scene& scene, const SkinPoints& points, const std::vector<int>& bones) {
  for (size_t i = 0; i < points.points.size(); ++i)
    for (const CornerRef& ref : points.points[i].corners)
      scene.meshes[ref.mesh].triangles[ref.triangle].corners[ref.corner].bone = bones[i];
}

} // namespace gb

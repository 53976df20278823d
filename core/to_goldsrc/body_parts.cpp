#include "core/to_goldsrc/body_parts.h"

#include "core/error.h"
#include "core/math.h"
#include "core/submodel_counts.h"
#include "core/to_goldsrc/safe_names.h"

#include <cstdint>

namespace gb {
namespace {

// Bone-local corners of a mesh's triangles, in the bind pose the compiler will use.
struct LocalCorners {
  BoneFrames frames;
  explicit LocalCorners(const Scene& scene, const Mesh& mesh)
      : frames(bone_frames(mesh.bind_pose.size() == scene.bones.size()
                               ? world_matrices(scene.bones, mesh.bind_pose)
                               : rest_world_matrices(scene.bones))) {}
  // False when a corner names no bone of the frames: the compiler reports that mesh itself.
  bool of(const Triangle& t, SubmodelCounter::Corner (&out)[3]) const {
    for (size_t i = 0; i < 3; ++i) {
      const Vertex& v = t.corners[i];
      if (v.bone < 0 || size_t(v.bone) >= frames.origin.size()) return false;
      const glm::mat3& inv = frames.inverse_rotation[size_t(v.bone)];
      out[i] = {v.bone, inv * (v.position - frames.origin[size_t(v.bone)]),
                unit_normal(inv * v.normal)};
    }
    return true;
  }
};

// Meshes grouped by identical bind pose, in order of first appearance.
std::vector<Mesh> merge_by_bind_pose(std::vector<Mesh> meshes, std::vector<std::string>* report) {
  std::vector<Mesh> merged;
  for (Mesh& mesh : meshes) {
    if (mesh.triangles.empty()) continue;
    Mesh* into = nullptr;
    for (Mesh& m : merged)
      if (m.bind_pose == mesh.bind_pose) into = &m;
    if (!into) {
      merged.push_back(std::move(mesh));
      continue;
    }
    if (report) report->push_back("mesh \"" + mesh.name + "\" merged into \"" + into->name + "\"");
    into->triangles.insert(into->triangles.end(), mesh.triangles.begin(), mesh.triangles.end());
  }
  return merged;
}

// Splits a mesh into pieces within the limits, keeping triangle order. Materials stand for
// textures (two materials sharing a texture only make the count larger than the compiler's).
std::vector<Mesh> split_to_limits(const Scene& scene, Mesh mesh, const EngineLimits& limits) {
  std::vector<Mesh> pieces;
  const LocalCorners local(scene, mesh);
  SubmodelCounter counter;
  size_t triangles = 0;
  for (const Triangle& t : mesh.triangles) {
    SubmodelCounter::Corner corners[3];
    const bool known = local.of(t, corners);
    const auto fits = [&] {
      return triangles + 1 <= size_t(limits.triangles) &&
             (!known || counter.add_within(t.material, corners, size_t(limits.vertices),
                                           size_t(limits.normals)));
    };
    if (pieces.empty() || !fits()) {
      pieces.push_back(Mesh{mesh.name, {}, mesh.bind_pose});
      counter = SubmodelCounter{};
      triangles = 0;
      if (known) counter.add_within(t.material, corners, SIZE_MAX, SIZE_MAX);
    }
    ++triangles;
    pieces.back().triangles.push_back(t);
  }
  if (pieces.size() > 1)
    for (size_t i = 0; i < pieces.size(); ++i) pieces[i].name += "_part" + std::to_string(i + 1);
  return pieces;
}

} // namespace

SubmodelCount count_submodel(const Scene& scene, const Mesh& mesh, const EngineLimits& limits) {
  SubmodelCount count;
  const LocalCorners local(scene, mesh);
  SubmodelCounter counter;
  for (const Triangle& t : mesh.triangles) {
    SubmodelCounter::Corner corners[3];
    if (local.of(t, corners)) counter.add_within(t.material, corners, SIZE_MAX, SIZE_MAX);
  }
  count.vertices = counter.vertices();
  count.normals = counter.normals();
  count.triangles = mesh.triangles.size();
  if (count.vertices > size_t(limits.vertices) || count.normals > size_t(limits.normals) ||
      count.triangles > size_t(limits.triangles))
    count.pieces = split_to_limits(scene, mesh, limits).size();
  return count;
}

void build_body_parts(Scene& scene, const EngineLimits& limits, const std::string& source,
                      std::vector<std::string>* report) {
  if (!scene.game.body_parts.empty()) return;
  std::vector<Mesh> submodels;
  for (Mesh& merged : merge_by_bind_pose(std::move(scene.meshes), report)) {
    const std::string name = merged.name;
    const size_t triangles = merged.triangles.size();
    std::vector<Mesh> pieces = split_to_limits(scene, std::move(merged), limits);
    if (pieces.size() > 1 && report)
      report->push_back("mesh \"" + name + "\" (" + std::to_string(triangles) +
                        " triangles) split into " + std::to_string(pieces.size()) +
                        " body parts to stay within " + std::to_string(limits.vertices) +
                        " vertices and normals per submodel");
    for (Mesh& piece : pieces) submodels.push_back(std::move(piece));
  }
  if (submodels.size() > size_t(limits.body_parts))
    fail_in_file(source, "the model needs " + std::to_string(submodels.size()) +
                             " body parts (meshes in different bind poses, or over " +
                             std::to_string(limits.vertices) + " vertices), the engine allows " +
                             std::to_string(limits.body_parts));
  scene.meshes = std::move(submodels);
  // Submodel names become SMD file names in a QC project: safe and unique.
  std::vector<std::string> names;
  for (const Mesh& mesh : scene.meshes) names.push_back(safe_name(mesh.name, 60, "mesh"));
  make_names_unique(names, 60);
  for (size_t i = 0; i < scene.meshes.size(); ++i) {
    scene.meshes[i].name = names[i];
    BodyModel model;
    model.name = names[i];
    model.mesh = int(i);
    scene.game.body_parts.push_back(
        BodyPart{i == 0 ? "body" : "body" + std::to_string(i + 1), {model}});
  }
}

} // namespace gb

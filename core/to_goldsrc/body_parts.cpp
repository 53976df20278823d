#include "core/to_goldsrc/body_parts.h"

#include "core/error.h"
#include "core/to_goldsrc/safe_names.h"

#include <set>
#include <tuple>

namespace gb {
namespace {

using Key = std::tuple<int, float, float, float>; // bone and a vector, compared exactly

// Counts of unique vertices and normals of a growing submodel.
struct SubmodelCounter {
  std::set<Key> positions, normals;
  size_t triangles = 0;

  bool fits_with(const Triangle& t, const SubmodelLimits& limits) const {
    size_t new_positions = 0, new_normals = 0;
    for (const Vertex& v : t.corners) {
      new_positions += !positions.count(key(v.bone, v.position));
      new_normals += !normals.count(key(v.bone, v.normal));
    }
    return positions.size() + new_positions <= size_t(limits.vertices) &&
           normals.size() + new_normals <= size_t(limits.vertices) &&
           triangles + 1 <= size_t(limits.triangles);
  }
  void add(const Triangle& t) {
    for (const Vertex& v : t.corners) {
      positions.insert(key(v.bone, v.position));
      normals.insert(key(v.bone, v.normal));
    }
    ++triangles;
  }
  static Key key(int bone, const glm::vec3& v) { return {bone, v.x, v.y, v.z}; }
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

// Splits a mesh into pieces within the limits, keeping triangle order.
std::vector<Mesh> split_to_limits(Mesh mesh, const SubmodelLimits& limits) {
  std::vector<Mesh> pieces;
  SubmodelCounter counter;
  for (const Triangle& t : mesh.triangles) {
    if (pieces.empty() || !counter.fits_with(t, limits)) {
      pieces.push_back(Mesh{mesh.name, {}, mesh.bind_pose});
      counter = SubmodelCounter{};
    }
    counter.add(t);
    pieces.back().triangles.push_back(t);
  }
  if (pieces.size() > 1)
    for (size_t i = 0; i < pieces.size(); ++i) pieces[i].name += "_part" + std::to_string(i + 1);
  return pieces;
}

} // namespace

void build_body_parts(Scene& scene, const SubmodelLimits& limits, const std::string& source,
                      std::vector<std::string>* report) {
  if (!scene.game.body_parts.empty()) return;
  std::vector<Mesh> submodels;
  for (Mesh& merged : merge_by_bind_pose(std::move(scene.meshes), report)) {
    const std::string name = merged.name;
    const size_t triangles = merged.triangles.size();
    std::vector<Mesh> pieces = split_to_limits(std::move(merged), limits);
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

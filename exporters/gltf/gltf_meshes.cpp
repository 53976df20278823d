// Scene meshes as skinned glTF meshes (one primitive per material) and the nodes that show
// them, one per body part submodel.
#include "core/error.h"
#include "exporters/gltf/gltf_steps.h"

#include <bit>
#include <map>
#include <unordered_map>

namespace gb::gltf {
namespace {

struct Corner {
  glm::vec3 position;
  glm::vec3 normal;
  glm::vec2 uv; // glTF: origin top-left
  uint16_t joint;
};

using CornerKey = std::array<uint32_t, 9>; // exact bits of a corner

struct CornerKeyHash {
  size_t operator()(const CornerKey& key) const {
    uint64_t h = 14695981039346656037ull; // FNV-1a over the words
    for (uint32_t word : key) h = (h ^ word) * 1099511628211ull;
    return size_t(h ^ (h >> 32));
  }
};

// Corners are numbered in order of first use, so the lookup's own order never shows.
struct Primitive {
  std::vector<Corner> corners;
  std::vector<uint32_t> indices;
  std::unordered_map<CornerKey, uint32_t, CornerKeyHash> lookup;
};

CornerKey key_of(const Corner& c) {
  return {std::bit_cast<uint32_t>(c.position.x),
          std::bit_cast<uint32_t>(c.position.y),
          std::bit_cast<uint32_t>(c.position.z),
          std::bit_cast<uint32_t>(c.normal.x),
          std::bit_cast<uint32_t>(c.normal.y),
          std::bit_cast<uint32_t>(c.normal.z),
          std::bit_cast<uint32_t>(c.uv.x),
          std::bit_cast<uint32_t>(c.uv.y),
          uint32_t(c.joint)};
}

void add_corner(Primitive& p, const Corner& corner) {
  auto [it, inserted] = p.lookup.try_emplace(key_of(corner), uint32_t(p.corners.size()));
  if (inserted) p.corners.push_back(corner);
  p.indices.push_back(it->second);
}

// Per bone: the matrix taking a vertex authored in the mesh's bind pose to where the rest
// pose shows it (W_rest * W_bind^-1); identity when both poses agree.
std::vector<glm::mat4> rebind_matrices(const Scenes& scenes, int mesh) {
  const auto& bones = scenes.converted.bones;
  std::vector<glm::mat4> rest = node_world_matrices(bones, rest_node_poses(scenes));
  std::vector<glm::mat4> result(bones.size(), glm::mat4(1.0f));
  const Mesh& source = scenes.source.meshes[size_t(mesh)];
  if (source.bind_pose.size() != bones.size()) return result;
  std::vector<glm::mat4> bind = node_world_matrices(bones, bind_node_poses(scenes, mesh));
  for (size_t b = 0; b < bones.size(); ++b)
    if (!(source.bind_pose[b] == scenes.source.bones[b].rest))
      result[b] = rest[b] * glm::inverse(bind[b]);
  return result;
}

Corner make_corner(const Vertex& v, const std::vector<glm::mat4>& rebind, const std::string& mesh) {
  if (!rebind.empty() && (v.bone < 0 || size_t(v.bone) >= rebind.size()))
    fail_in_file(mesh, "vertex bound to bone " + std::to_string(v.bone) + " of " +
                           std::to_string(rebind.size()));
  Corner c{v.position, v.normal, {v.uv.x, 1.0f - v.uv.y}, uint16_t(rebind.empty() ? 0 : v.bone)};
  if (!rebind.empty()) {
    const glm::mat4& m = rebind[size_t(v.bone)];
    c.position = glm::vec3(m * glm::vec4(v.position, 1.0f));
    c.normal = glm::mat3(m) * v.normal;
  }
  // glTF wants unit normals; a zero normal (degenerate source) gets "up".
  float length = glm::length(c.normal);
  c.normal = length > 1e-6f ? c.normal / length : glm::vec3(0.0f, 1.0f, 0.0f);
  return c;
}

Json primitive_json(Document& doc, const Primitive& p, bool skinned, bool wide_joints) {
  std::vector<glm::vec3> positions, normals;
  std::vector<glm::vec2> uvs;
  std::vector<uint16_t> joints;
  for (const Corner& c : p.corners) {
    positions.push_back(c.position);
    normals.push_back(c.normal);
    uvs.push_back(c.uv);
    joints.push_back(c.joint);
  }
  Json attributes = Json::object();
  attributes["POSITION"] = add_vec3(doc, positions, kArrayBuffer, true);
  attributes["NORMAL"] = add_vec3(doc, normals, kArrayBuffer, false);
  attributes["TEXCOORD_0"] = add_vec2(doc, uvs, kArrayBuffer);
  if (skinned) {
    attributes["JOINTS_0"] = add_joints(doc, joints, wide_joints);
    attributes["WEIGHTS_0"] =
        add_vec4(doc, std::vector<glm::vec4>(joints.size(), {1, 0, 0, 0}), kArrayBuffer);
  }
  Json json = Json::object();
  json["attributes"] = std::move(attributes);
  json["indices"] = add_indices(doc, p.indices, uint32_t(p.corners.size()));
  return json;
}

int write_mesh(Document& doc, const Scenes& scenes, int index) {
  const Mesh& mesh = scenes.converted.meshes[size_t(index)];
  const bool skinned = !scenes.converted.bones.empty();
  std::vector<glm::mat4> rebind;
  if (skinned) rebind = rebind_matrices(scenes, index);
  std::map<int, Primitive> primitives; // by material: sorted, so the output order is fixed
  for (const Triangle& t : mesh.triangles) {
    int material =
        (t.material >= 0 && size_t(t.material) < scenes.source.materials.size()) ? t.material : -1;
    Primitive& p = primitives[material];
    for (const Vertex& v : t.corners) add_corner(p, make_corner(v, rebind, mesh.name));
  }
  if (primitives.empty()) return -1;
  Json list = Json::array();
  for (const auto& [material, p] : primitives) {
    Json json = primitive_json(doc, p, skinned, scenes.converted.bones.size() > 256);
    if (material >= 0) json["material"] = material;
    Json variants = material >= 0 ? variant_mappings(scenes.source, material) : Json();
    if (!variants.is_null()) json["extensions"] = {{"KHR_materials_variants", std::move(variants)}};
    list.push_back(std::move(json));
  }
  Json json = Json::object();
  json["name"] = mesh.name;
  json["primitives"] = std::move(list);
  return append(doc, "meshes", std::move(json));
}

int mesh_node(Document& doc, const std::string& name, int mesh, int skin, Json extras) {
  Json node = Json::object();
  node["name"] = name;
  if (mesh >= 0) {
    node["mesh"] = mesh;
    if (skin >= 0) node["skin"] = skin;
  }
  if (!extras.is_null()) node["extras"] = std::move(extras);
  return append(doc, "nodes", std::move(node));
}

} // namespace

std::vector<int> write_meshes(Document& doc, const Scenes& scenes) {
  std::vector<int> meshes;
  for (size_t i = 0; i < scenes.converted.meshes.size(); ++i)
    meshes.push_back(write_mesh(doc, scenes, int(i)));
  return meshes;
}

std::vector<int> write_mesh_nodes(Document& doc, const Scenes& scenes,
                                  const std::vector<int>& meshes, int skin) {
  std::vector<int> nodes;
  std::vector<bool> shown(meshes.size(), false);
  const auto& parts = scenes.source.game.body_parts;
  for (size_t part = 0; part < parts.size(); ++part) {
    for (size_t j = 0; j < parts[part].models.size(); ++j) {
      const BodyModel& model = parts[part].models[j];
      bool valid = model.mesh >= 0 && size_t(model.mesh) < meshes.size();
      if (valid) shown[size_t(model.mesh)] = true;
      Json extras = {{"bodygroup", parts[part].name},
                     {"bodypart", part},
                     {"index", j},
                     {"default", j == 0},
                     {"model", model.name}};
      nodes.push_back(mesh_node(doc, parts[part].name + "/" + model.name,
                                valid ? meshes[size_t(model.mesh)] : -1, skin, std::move(extras)));
    }
  }
  // Meshes no body part names (scenes that never had a QC) are shown as they are.
  for (size_t i = 0; i < meshes.size(); ++i)
    if (!shown[i] && meshes[i] >= 0)
      nodes.push_back(mesh_node(doc, scenes.converted.meshes[i].name, meshes[i], skin, nullptr));
  return nodes;
}

} // namespace gb::gltf

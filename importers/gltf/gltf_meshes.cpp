// Mesh node instances as scene meshes: attributes read and checked, primitives triangulated,
// vertices placed in model space (rest pose for rigid meshes, the skin's bind pose for skinned
// ones) with their skin influences.
#include "importers/gltf/gltf_internal.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace gb::gltf_in {
namespace {

// Where one primitive's vertices go.
struct Placement {
  bool skinned = false;
  glm::mat4 world{1.0f};          // rigid meshes: node world at rest
  int rigid_bone = -1;            // rigid meshes: bone to follow
  std::vector<int> bone_of_joint; // skinned: skin joint -> scene bone
};

struct Attributes {
  std::vector<glm::vec3> positions, normals;
  std::vector<glm::vec2> uvs;
  std::vector<glm::vec4> colors; // COLOR_0, linear RGBA; empty when absent
  std::vector<std::vector<BoneWeight>> weights;
};

std::string primitive_name(size_t mesh, size_t primitive) {
  return "mesh " + std::to_string(mesh) + " primitive " + std::to_string(primitive);
}

AccessorData attribute(const Context& ctx, const tinygltf::Primitive& p, const std::string& name,
                       const std::string& where, int components, size_t count) {
  const AccessorData data = read_accessor(ctx, p.attributes.at(name), name + " of " + where);
  if (data.components != components || (count != size_t(-1) && data.count != count))
    ctx.fail(where + ": " + name + " has " + std::to_string(data.count) + " elements of " +
             std::to_string(data.components) + " components, expected " +
             (count == size_t(-1) ? std::string("") : std::to_string(count) + " of ") +
             std::to_string(components));
  return data;
}

std::vector<BoneWeight> normalised(std::map<int, float> sums) {
  std::vector<BoneWeight> weights;
  float total = 0.0f;
  for (const auto& [bone, w] : sums)
    if (w > 0.0f) total += w;
  for (const auto& [bone, w] : sums)
    if (w > 0.0f) weights.push_back({bone, w / total});
  // Heaviest first (ties by bone): deterministic, and weights[0] is Vertex::bone.
  std::stable_sort(weights.begin(), weights.end(),
                   [](const BoneWeight& a, const BoneWeight& b) { return a.weight > b.weight; });
  return weights;
}

void read_weights(const Context& ctx, const tinygltf::Primitive& p, const std::string& where,
                  const Placement& place, Attributes& out) {
  const size_t count = out.positions.size();
  std::vector<std::map<int, float>> sums(count);
  for (int set = 0; p.attributes.count("JOINTS_" + std::to_string(set)); ++set) {
    const std::string j = "JOINTS_" + std::to_string(set), w = "WEIGHTS_" + std::to_string(set);
    if (!p.attributes.count(w)) ctx.fail(where + ": " + j + " without " + w);
    const AccessorData joints = attribute(ctx, p, j, where, 4, count);
    const AccessorData weights = attribute(ctx, p, w, where, 4, count);
    for (size_t v = 0; v < count; ++v)
      for (int c = 0; c < 4; ++c) {
        const double weight = weights.at(v, c), joint = joints.at(v, c);
        if (!(weight > 0.0)) continue;
        if (joint < 0 || joint >= double(place.bone_of_joint.size()))
          ctx.fail(where + ": " + j + " vertex " + std::to_string(v) + " names joint " +
                   std::to_string(int64_t(joint)) + " of a skin with " +
                   std::to_string(place.bone_of_joint.size()) + " joints");
        sums[v][place.bone_of_joint[size_t(joint)]] += float(weight);
      }
  }
  for (size_t v = 0; v < count; ++v) out.weights.push_back(normalised(std::move(sums[v])));
}

glm::vec2 uv_of(const glm::vec2& gltf, const TextureUse& use) {
  const glm::vec3 t = use.transform * glm::vec3(gltf, 1.0f);
  return {t.x, 1.0f - t.y}; // scene uv: v grows upward
}

Attributes read_attributes(Context& ctx, const tinygltf::Primitive& p, const std::string& where,
                           const Placement& place, const TextureUse& use,
                           const std::vector<double>& morph_weights) {
  Attributes out;
  std::vector<glm::vec3> positions = vec3s(attribute(ctx, p, "POSITION", where, 3, size_t(-1)));
  const size_t count = positions.size();
  std::vector<glm::vec3> normals;
  if (p.attributes.count("NORMAL")) normals = vec3s(attribute(ctx, p, "NORMAL", where, 3, count));
  apply_morph_targets(ctx, p, where, morph_weights, positions, normals);
  const glm::mat3 normal_matrix = glm::transpose(glm::inverse(glm::mat3(place.world)));
  for (const glm::vec3& local : positions)
    out.positions.push_back(glm::vec3(place.world * glm::vec4(local, 1.0f)));
  for (const glm::vec3& normal : normals) out.normals.push_back(normal_matrix * normal);
  out.colors = read_colors(ctx, p, where, count);
  const std::string uv_name = "TEXCOORD_" + std::to_string(use.texcoord);
  if (p.attributes.count(uv_name)) {
    const AccessorData uv = attribute(ctx, p, uv_name, where, 2, count);
    for (size_t v = 0; v < count; ++v)
      out.uvs.push_back(uv_of({float(uv.at(v, 0)), float(uv.at(v, 1))}, use));
  }
  if (place.skinned) read_weights(ctx, p, where, place, out);
  return out;
}

std::vector<uint32_t> primitive_indices(const Context& ctx, const tinygltf::Primitive& p,
                                        const std::string& where, size_t vertices) {
  std::vector<uint32_t> indices;
  if (p.indices < 0) {
    for (size_t i = 0; i < vertices; ++i) indices.push_back(uint32_t(i));
    return indices;
  }
  const AccessorData data = read_accessor(ctx, p.indices, "indices of " + where);
  if (data.components != 1) ctx.fail(where + ": indices are not scalars");
  for (size_t i = 0; i < data.count; ++i) {
    const double index = data.values[i];
    if (index < 0 || index >= double(vertices))
      ctx.fail(where + ": index " + std::to_string(i) + " = " + std::to_string(int64_t(index)) +
               " out of range (" + std::to_string(vertices) + " vertices)");
    indices.push_back(uint32_t(index));
  }
  return indices;
}

// Corner triples of triangles, strips (every other one reversed) and fans, per the spec.
std::vector<std::array<uint32_t, 3>> triangles_of(int mode, const std::vector<uint32_t>& i) {
  std::vector<std::array<uint32_t, 3>> out;
  const size_t n = i.size();
  if (mode == TINYGLTF_MODE_TRIANGLES)
    for (size_t k = 0; k + 2 < n; k += 3) out.push_back({i[k], i[k + 1], i[k + 2]});
  if (mode == TINYGLTF_MODE_TRIANGLE_STRIP)
    for (size_t k = 0; k + 2 < n; ++k)
      out.push_back(k % 2 ? std::array{i[k + 1], i[k], i[k + 2]}
                          : std::array{i[k], i[k + 1], i[k + 2]});
  if (mode == TINYGLTF_MODE_TRIANGLE_FAN)
    for (size_t k = 1; k + 1 < n; ++k) out.push_back({i[k], i[k + 1], i[0]});
  // Strips and fans join pieces with repeated indices: those triangles have no area. Listed
  // triangles are kept as the file gives them.
  if (mode != TINYGLTF_MODE_TRIANGLES)
    std::erase_if(out, [](const auto& t) { return t[0] == t[1] || t[1] == t[2] || t[0] == t[2]; });
  return out;
}

Vertex make_vertex(const Attributes& a, uint32_t v, const Placement& place, const glm::vec3& flat) {
  Vertex vertex;
  vertex.position = a.positions[v];
  vertex.normal = a.normals.empty() ? flat : a.normals[v];
  const float length = glm::length(vertex.normal);
  vertex.normal = length > 1e-12f ? vertex.normal / length : flat;
  if (!a.uvs.empty()) vertex.uv = a.uvs[v];
  if (!a.colors.empty()) vertex.color = a.colors[v];
  if (place.skinned && !a.weights[v].empty()) {
    vertex.weights = a.weights[v];
    vertex.bone = vertex.weights[0].bone;
  } else {
    vertex.bone = std::max(0, place.rigid_bone);
    vertex.weights = {BoneWeight{vertex.bone, 1.0f}};
  }
  return vertex;
}

void warn_dropped(Context& ctx, const tinygltf::Primitive& p) {
  for (const auto& [name, accessor] : p.attributes)
    if (name.rfind("COLOR_", 0) == 0 && name != "COLOR_0")
      ctx.warn_once("colour", name + " and further vertex colour sets dropped (COLOR_0 is baked)");
}

void add_primitive(Context& ctx, size_t mesh, size_t index, const Placement& place,
                   const std::vector<double>& weights, MaterialTable& materials, Scene& scene,
                   Mesh& out) {
  const tinygltf::Primitive& p = ctx.model.meshes[mesh].primitives[index];
  const std::string where = primitive_name(mesh, index);
  if (p.mode < TINYGLTF_MODE_TRIANGLES && p.mode >= 0) {
    ctx.warn_once("mode" + std::to_string(p.mode),
                  where + ": points and lines skipped (mode " + std::to_string(p.mode) + ")");
    return;
  }
  if (p.mode > TINYGLTF_MODE_TRIANGLE_FAN)
    ctx.fail(where + ": unknown mode " + std::to_string(p.mode));
  if (!p.attributes.count("POSITION")) {
    ctx.warn(where + ": no POSITION, skipped");
    return;
  }
  if (p.material >= int(ctx.model.materials.size()))
    ctx.fail(where + ": material " + std::to_string(p.material) + " does not exist");
  warn_dropped(ctx, p);
  const int material = p.material >= 0 ? p.material : default_material(scene, materials);
  const TextureUse use = p.material >= 0 ? materials.uses[size_t(p.material)] : TextureUse{};
  const Attributes a = read_attributes(ctx, p, where, place, use, weights);
  const bool mirrored = !place.skinned && glm::determinant(glm::mat3(place.world)) < 0.0f;
  for (auto t : triangles_of(p.mode, primitive_indices(ctx, p, where, a.positions.size()))) {
    if (mirrored) std::swap(t[1], t[2]); // a mirroring transform turns the winding
    const glm::vec3 e =
        glm::cross(a.positions[t[1]] - a.positions[t[0]], a.positions[t[2]] - a.positions[t[0]]);
    const glm::vec3 flat = glm::length(e) > 0.0f ? glm::normalize(e) : glm::vec3(0, 1, 0);
    Triangle triangle;
    triangle.material = material;
    triangle.vertex_colored = !a.colors.empty();
    for (int c = 0; c < 3; ++c)
      triangle.corners[size_t(c)] = make_vertex(a, t[size_t(c)], place, flat);
    out.triangles.push_back(std::move(triangle));
  }
}

Placement placement(Context& ctx, const tinygltf::Node& node, int n, const Skeleton& skeleton,
                    const std::vector<glm::mat4>& world) {
  Placement place;
  if (node.skin >= 0) {
    if (size_t(node.skin) >= ctx.model.skins.size())
      ctx.fail("node " + std::to_string(n) + ": skin " + std::to_string(node.skin) +
               " does not exist");
    place.skinned = true;
    for (int joint : ctx.model.skins[size_t(node.skin)].joints)
      place.bone_of_joint.push_back(skeleton.bone_of_node[size_t(joint)]);
    return place; // the spec ignores a skinned mesh node's transform
  }
  place.world = world[size_t(n)];
  place.rigid_bone = skeleton.bind_bone_of_node[size_t(n)];
  return place;
}

// The glTF mesh's name when only this node shows it (what an exporter called the mesh), the
// node's name for instanced meshes, so that every scene mesh is told apart.
std::string mesh_name(const Context& ctx, int n) {
  const tinygltf::Node& node = ctx.model.nodes[size_t(n)];
  const std::string& name = ctx.model.meshes[size_t(node.mesh)].name;
  const auto users =
      std::count_if(ctx.model.nodes.begin(), ctx.model.nodes.end(),
                    [&](const tinygltf::Node& other) { return other.mesh == node.mesh; });
  if (!name.empty() && users == 1) return name;
  return !node.name.empty() ? node.name
                            : "mesh" + std::to_string(node.mesh) + "_node" + std::to_string(n);
}

} // namespace

void read_meshes(Context& ctx, const NodeTree& tree, const Skeleton& skeleton,
                 MaterialTable& materials, Scene& scene, std::vector<int>& mesh_of_node) {
  const std::vector<glm::mat4> world = world_matrices(tree, tree.rest);
  std::map<int, std::vector<BonePose>> skin_binds;
  mesh_of_node.assign(ctx.model.nodes.size(), -1);
  for (int n : tree.order) {
    const tinygltf::Node& node = ctx.model.nodes[size_t(n)];
    if (node.mesh < 0) continue;
    if (size_t(node.mesh) >= ctx.model.meshes.size())
      ctx.fail("node " + std::to_string(n) + ": mesh " + std::to_string(node.mesh) +
               " does not exist");
    const Placement place = placement(ctx, node, n, skeleton, world);
    Mesh mesh;
    const tinygltf::Mesh& source = ctx.model.meshes[size_t(node.mesh)];
    mesh.name = mesh_name(ctx, n);
    if (place.skinned) {
      auto [it, fresh] = skin_binds.try_emplace(node.skin);
      if (fresh) it->second = bind_pose_of_skin(ctx, tree, skeleton, scene.bones, node.skin);
      mesh.bind_pose = it->second;
    } else {
      for (const Bone& bone : scene.bones) mesh.bind_pose.push_back(bone.rest);
    }
    const std::vector<double> weights = morph_weights(ctx, node, size_t(node.mesh));
    for (size_t p = 0; p < source.primitives.size(); ++p)
      add_primitive(ctx, size_t(node.mesh), p, place, weights, materials, scene, mesh);
    mesh_of_node[size_t(n)] = int(scene.meshes.size());
    scene.meshes.push_back(std::move(mesh));
  }
}

} // namespace gb::gltf_in

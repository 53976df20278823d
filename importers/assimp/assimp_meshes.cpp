// Nodes carrying meshes as scene meshes: vertices placed in model space (the node's rest
// world composed with the bind pose of the skin for skinned meshes), skin influences gathered
// per vertex, uv and normals carried over.
#include "importers/assimp/assimp_internal.h"

#include <algorithm>
#include <cmath>

namespace gb::assimp_in {
namespace {

// Where one Assimp mesh's vertices go.
struct Placement {
  glm::dmat4 world{1.0};   // the node's rest world, file frame
  glm::dmat3 normals{1.0}; // inverse transpose of its linear part
  bool turn_winding = false;
  int rigid_bone = 0; // bone of vertices without influences
};

std::vector<BoneWeight> normalised(const std::map<int, float>& sums) {
  std::vector<BoneWeight> weights;
  float total = 0.0f;
  for (const auto& [bone, w] : sums) total += w;
  for (const auto& [bone, w] : sums) weights.push_back({bone, w / total});
  // Heaviest first (ties by bone index, the map's order): weights[0] is Vertex::bone.
  std::stable_sort(weights.begin(), weights.end(),
                   [](const BoneWeight& a, const BoneWeight& b) { return a.weight > b.weight; });
  return weights;
}

int bone_of(const NodeTree& tree, const Skeleton& skeleton, const aiBone& bone) {
  return skeleton.bone_of_node[size_t(tree.by_name.at(bone.mName.C_Str()))];
}

std::vector<std::vector<BoneWeight>> vertex_weights(const aiMesh& mesh, const NodeTree& tree,
                                                    const Skeleton& skeleton) {
  std::vector<std::map<int, float>> sums(mesh.mNumVertices);
  for (unsigned b = 0; b < mesh.mNumBones; ++b) {
    const aiBone& bone = *mesh.mBones[b];
    const int index = bone_of(tree, skeleton, bone);
    for (unsigned w = 0; w < bone.mNumWeights; ++w) {
      const aiVertexWeight& vw = bone.mWeights[w];
      if (vw.mVertexId < mesh.mNumVertices && vw.mWeight > 0.0f)
        sums[vw.mVertexId][index] += vw.mWeight;
    }
  }
  std::vector<std::vector<BoneWeight>> weights;
  for (const auto& s : sums) weights.push_back(normalised(s));
  return weights;
}

glm::dvec3 vec_of(const aiVector3D& v) {
  return {double(v.x), double(v.y), double(v.z)};
}

// FBX and OBJ colours are the 0..1 values the artist picked (sRGB); the scene holds linear ones.
float linear_of_display(float value) {
  value = std::clamp(value, 0.0f, 1.0f);
  return value <= 0.04045f ? value / 12.92f : std::pow((value + 0.055f) / 1.055f, 2.4f);
}

// The vertex without its influences; normal zero when the file has none (or a degenerate one).
Vertex make_vertex(const aiMesh& mesh, unsigned v, unsigned uv_set, const Placement& place,
                   const Frame& frame) {
  Vertex vertex;
  const glm::dvec3 model = glm::dvec3(place.world * glm::dvec4(vec_of(mesh.mVertices[v]), 1.0));
  vertex.position = glm::vec3(frame.scale * (frame.axes * model));
  vertex.normal = glm::vec3(0.0f);
  if (mesh.mNormals) {
    const glm::dvec3 normal = frame.axes * (place.normals * vec_of(mesh.mNormals[v]));
    const double length = glm::length(normal);
    if (length > 1e-12) vertex.normal = glm::vec3(normal / length);
  }
  if (mesh.mTextureCoords[uv_set])
    vertex.uv = {mesh.mTextureCoords[uv_set][v].x, mesh.mTextureCoords[uv_set][v].y};
  if (const aiColor4D* colors = mesh.mColors[0])
    vertex.color = {linear_of_display(colors[v].r), linear_of_display(colors[v].g),
                    linear_of_display(colors[v].b), std::clamp(colors[v].a, 0.0f, 1.0f)};
  vertex.bone = place.rigid_bone;
  return vertex;
}

void add_mesh(Context& ctx, const aiMesh& mesh, const Placement& place, const Frame& frame,
              const MaterialTable& materials, const std::vector<std::vector<BoneWeight>>& weights,
              Mesh& out) {
  const std::string where = "mesh '" + std::string(mesh.mName.C_Str()) + "'";
  if (mesh.mNumAnimMeshes > 0)
    ctx.warn_once("blend shapes", where + ": blend shapes dropped (Half-Life models have none)");
  if (mesh.mColors[1])
    ctx.warn_once("colours", "vertex colour sets after the first dropped (the first is baked)");
  unsigned uv_set = materials.uv_channel[mesh.mMaterialIndex];
  if (uv_set >= AI_MAX_NUMBER_OF_TEXTURECOORDS || !mesh.mTextureCoords[uv_set]) uv_set = 0;
  int unweighted = 0;
  for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
    const aiFace& face = mesh.mFaces[f];
    if (face.mNumIndices != 3) continue; // SortByPType keeps points and lines apart
    std::array<unsigned, 3> t{face.mIndices[0], face.mIndices[1], face.mIndices[2]};
    if (place.turn_winding) std::swap(t[1], t[2]);
    Triangle triangle;
    triangle.material = materials.scene_material[mesh.mMaterialIndex];
    triangle.vertex_colored = mesh.mColors[0] != nullptr;
    for (size_t c = 0; c < 3; ++c) {
      Vertex& vertex = triangle.corners[c];
      vertex = make_vertex(mesh, t[c], uv_set, place, frame);
      if (!weights.empty() && !weights[t[c]].empty()) {
        vertex.weights = weights[t[c]];
        vertex.bone = vertex.weights[0].bone;
      } else {
        unweighted += weights.empty() ? 0 : 1;
        vertex.weights = {BoneWeight{vertex.bone, 1.0f}};
      }
    }
    const auto& k = triangle.corners;
    const glm::vec3 e = glm::cross(k[1].position - k[0].position, k[2].position - k[0].position);
    const glm::vec3 flat = glm::length(e) > 0.0f ? glm::normalize(e) : glm::vec3(0, 1, 0);
    for (Vertex& vertex : triangle.corners)
      if (vertex.normal == glm::vec3(0.0f)) vertex.normal = flat;
    out.triangles.push_back(std::move(triangle));
  }
  if (unweighted > 0)
    ctx.warn(where + ": " + std::to_string(unweighted) +
             " triangle corners without skin "
             "weights; bound to bone " +
             std::to_string(place.rigid_bone));
}

// Bind worlds (file frame) of every bone for the skinned meshes of one node: joints from
// their offset matrices (mesh space -> bone space at bind, so bone = node world * offset^-1),
// other bones follow their parent at their rest local.
std::vector<glm::dmat4> bind_worlds(const aiScene& scene, const aiNode& node,
                                    const glm::dmat4& node_world, const NodeTree& tree,
                                    const Skeleton& skeleton, const std::vector<Bone>& bones,
                                    const std::vector<glm::dmat4>& rest_worlds) {
  std::vector<glm::dmat4> bind(bones.size());
  std::vector<bool> known(bones.size(), false);
  for (unsigned i = 0; i < node.mNumMeshes; ++i) {
    const aiMesh& mesh = *scene.mMeshes[node.mMeshes[i]];
    for (unsigned b = 0; b < mesh.mNumBones; ++b) {
      const int index = bone_of(tree, skeleton, *mesh.mBones[b]);
      if (known[size_t(index)]) continue;
      bind[size_t(index)] = node_world * glm::inverse(matrix_of(mesh.mBones[b]->mOffsetMatrix));
      known[size_t(index)] = true;
    }
  }
  for (size_t b = 0; b < bones.size(); ++b) {
    if (known[b]) continue;
    const int parent = bones[b].parent;
    bind[b] = parent < 0 ? rest_worlds[b]
                         : bind[size_t(parent)] * glm::inverse(rest_worlds[size_t(parent)]) *
                               rest_worlds[b];
  }
  return bind;
}

std::string mesh_name(const aiScene& scene, const aiNode& node, size_t index,
                      std::set<std::string>& taken) {
  std::string name = node.mName.C_Str();
  if (name.empty() && node.mNumMeshes > 0) name = scene.mMeshes[node.mMeshes[0]]->mName.C_Str();
  if (name.empty()) name = "mesh" + std::to_string(index);
  std::string candidate = name;
  for (int n = 2; !taken.insert(candidate).second; ++n) candidate = name + "_" + std::to_string(n);
  return candidate;
}

} // namespace

void read_meshes(Context& ctx, const aiScene& scene, const NodeTree& tree, const Skeleton& skeleton,
                 const Frame& frame, const MaterialTable& materials, Scene& out) {
  const std::vector<glm::dmat4> world = world_matrices(tree, tree.rest);
  const std::vector<glm::dmat4> rest_bones = bone_worlds(skeleton, world);
  std::set<std::string> names;
  for (size_t n = 0; n < tree.nodes.size(); ++n) {
    const aiNode& node = *tree.nodes[n];
    if (node.mNumMeshes == 0) continue;
    Placement place;
    place.world = world[n];
    place.normals = glm::transpose(glm::inverse(glm::dmat3(world[n])));
    place.turn_winding = (glm::determinant(glm::dmat3(world[n])) < 0.0) != frame.mirrored;
    place.rigid_bone = std::max(0, skeleton.bind_bone_of_node[n]);
    bool skinned = false;
    for (unsigned i = 0; i < node.mNumMeshes; ++i)
      skinned |= scene.mMeshes[node.mMeshes[i]]->mNumBones > 0;
    Mesh mesh;
    mesh.name = mesh_name(scene, node, out.meshes.size(), names);
    if (skinned)
      mesh.bind_pose = rigid_poses(
          ctx, out.bones, bind_worlds(scene, node, world[n], tree, skeleton, out.bones, rest_bones),
          frame);
    else
      for (const Bone& bone : out.bones) mesh.bind_pose.push_back(bone.rest);
    for (unsigned i = 0; i < node.mNumMeshes; ++i) {
      const aiMesh& source = *scene.mMeshes[node.mMeshes[i]];
      if (!(source.mPrimitiveTypes & aiPrimitiveType_TRIANGLE)) {
        ctx.warn_once("lines", "points and lines skipped (Half-Life models have triangles only)");
        continue;
      }
      const auto weights = source.mNumBones ? vertex_weights(source, tree, skeleton)
                                            : std::vector<std::vector<BoneWeight>>{};
      add_mesh(ctx, source, place, frame, materials, weights, mesh);
    }
    if (!mesh.triangles.empty()) out.meshes.push_back(std::move(mesh));
  }
  if (out.meshes.empty()) ctx.fail("no triangles (only points or lines)");
}

} // namespace gb::assimp_in

// Which nodes become bones, their names and parents, and rigid local poses from model-space
// matrices.
#include "importers/assimp/assimp_internal.h"

#include "core/math.h"

#include <cmath>

#include <glm/gtc/quaternion.hpp>

namespace gb::assimp_in {
namespace {

int nearest_marked(const NodeTree& tree, const std::vector<bool>& marked, int node) {
  while (node >= 0 && !marked[size_t(node)]) node = tree.parent[size_t(node)];
  return node;
}

bool has_mesh(const aiScene& scene, const aiNode& node, bool skinned) {
  for (unsigned i = 0; i < node.mNumMeshes; ++i)
    if ((scene.mMeshes[node.mMeshes[i]]->mNumBones > 0) == skinned) return true;
  return false;
}

void mark_joints(Context& ctx, const aiScene& scene, const NodeTree& tree,
                 std::vector<bool>& marked) {
  for (unsigned m = 0; m < scene.mNumMeshes; ++m) {
    const aiMesh& mesh = *scene.mMeshes[m];
    for (unsigned b = 0; b < mesh.mNumBones; ++b) {
      const auto found = tree.by_name.find(mesh.mBones[b]->mName.C_Str());
      if (found == tree.by_name.end())
        ctx.fail("mesh '" + std::string(mesh.mName.C_Str()) + "': bone '" +
                 mesh.mBones[b]->mName.C_Str() + "' names no node");
      marked[size_t(found->second)] = true;
    }
  }
}

// Nodes between two bones are needed for the tree; nodes above the top bones are not (their
// transforms fold into the root bones).
void mark_between(const NodeTree& tree, std::vector<bool>& marked) {
  const std::vector<bool> before = marked;
  for (size_t n = 0; n < marked.size(); ++n) {
    if (!before[n]) continue;
    const int above = nearest_marked(tree, before, tree.parent[n]);
    if (above < 0) continue;
    for (int p = tree.parent[n]; p != above; p = tree.parent[size_t(p)]) marked[size_t(p)] = true;
  }
}

std::vector<bool> marked_nodes(Context& ctx, const aiScene& scene, const NodeTree& tree) {
  std::vector<bool> marked(tree.nodes.size(), false);
  bool skinned = false;
  for (unsigned m = 0; m < scene.mNumMeshes; ++m) skinned |= scene.mMeshes[m]->mNumBones > 0;
  if (skinned) {
    mark_joints(ctx, scene, tree, marked);
    // An unskinned mesh outside every joint hierarchy gets a bone of its own.
    for (size_t n = 0; n < tree.nodes.size(); ++n)
      if (has_mesh(scene, *tree.nodes[n], false) && nearest_marked(tree, marked, int(n)) < 0)
        marked[n] = true;
    mark_between(tree, marked);
    return marked;
  }
  // No skin: every mesh node and its ancestors, so that node animations survive. Assimp's
  // root stands for the file itself (OBJ: named after it; FBX: "RootNode") and is a bone only
  // when it carries meshes.
  for (size_t n = 0; n < tree.nodes.size(); ++n) {
    if (tree.nodes[n]->mNumMeshes == 0) continue;
    for (int p = int(n); p > 0; p = tree.parent[size_t(p)]) marked[size_t(p)] = true;
    if (n == 0) marked[0] = true;
  }
  return marked;
}

// Rotation of a model-space matrix with its scale (and mirroring) taken out.
glm::dmat3 rotation_of(const glm::dmat3& linear, bool& scaled) {
  glm::dmat3 r = linear;
  for (int c = 0; c < 3; ++c) {
    const double length = glm::length(r[c]);
    if (std::abs(length - 1.0) > 1e-3) scaled = true;
    if (length > 0.0) r[c] /= length;
  }
  if (glm::determinant(r) < 0.0) {
    scaled = true;
    r[0] = -r[0];
  }
  // Through a quaternion, so that shear or rounding leaves a proper rotation.
  return glm::mat3_cast(glm::normalize(glm::quat_cast(r)));
}

} // namespace

Skeleton choose_bones(Context& ctx, const aiScene& scene, const NodeTree& tree) {
  const std::vector<bool> marked = marked_nodes(ctx, scene, tree);
  Skeleton skeleton;
  skeleton.bone_of_node.assign(tree.nodes.size(), -1);
  skeleton.bind_bone_of_node.assign(tree.nodes.size(), -1);
  for (size_t n = 0; n < tree.nodes.size(); ++n) {
    if (!marked[n]) continue;
    skeleton.bone_of_node[n] = int(skeleton.node_of_bone.size());
    skeleton.node_of_bone.push_back(int(n));
  }
  for (size_t n = 0; n < tree.nodes.size(); ++n) {
    const int bind = nearest_marked(tree, marked, int(n));
    skeleton.bind_bone_of_node[n] = bind >= 0 ? skeleton.bone_of_node[size_t(bind)] : -1;
  }
  return skeleton;
}

std::vector<Bone> make_bones(Context& ctx, const NodeTree& tree, const Skeleton& skeleton,
                             const Frame& frame) {
  std::vector<Bone> bones;
  std::set<std::string> names;
  for (int node : skeleton.node_of_bone) {
    Bone bone;
    bone.name = tree.nodes[size_t(node)]->mName.C_Str();
    if (bone.name.empty()) bone.name = "node" + std::to_string(node);
    // Half-Life finds bones by name, so a repeated name is made unique.
    if (!names.insert(bone.name).second) {
      ctx.warn("node " + std::to_string(node) + ": bone name '" + bone.name + "' repeats; renamed");
      bone.name += "_node" + std::to_string(node);
      names.insert(bone.name);
    }
    int parent = tree.parent[size_t(node)];
    while (parent >= 0 && skeleton.bone_of_node[size_t(parent)] < 0)
      parent = tree.parent[size_t(parent)];
    bone.parent = parent >= 0 ? skeleton.bone_of_node[size_t(parent)] : -1;
    bones.push_back(std::move(bone));
  }
  const std::vector<BonePose> rest =
      rigid_poses(ctx, bones, bone_worlds(skeleton, world_matrices(tree, tree.rest)), frame);
  for (size_t b = 0; b < bones.size(); ++b) bones[b].rest = rest[b];
  return bones;
}

std::vector<glm::dmat4> bone_worlds(const Skeleton& skeleton,
                                    const std::vector<glm::dmat4>& node_worlds) {
  std::vector<glm::dmat4> worlds;
  for (int node : skeleton.node_of_bone) worlds.push_back(node_worlds[size_t(node)]);
  return worlds;
}

std::vector<BonePose> rigid_poses(Context& ctx, const std::vector<Bone>& bones,
                                  const std::vector<glm::dmat4>& worlds, const Frame& frame) {
  bool scaled = false;
  std::vector<glm::dmat4> rigid(bones.size());
  for (size_t b = 0; b < bones.size(); ++b) {
    const glm::dmat4 m = to_scene(frame, worlds[b]);
    rigid[b] = glm::dmat4(rotation_of(glm::dmat3(m), scaled));
    rigid[b][3] = m[3];
  }
  if (scaled)
    ctx.warn_once("scale", "node scale (or mirroring) dropped from bone poses: Half-Life bones "
                           "carry rotation and translation only (vertices keep their places)");
  std::vector<BonePose> poses(bones.size());
  for (size_t b = 0; b < bones.size(); ++b) {
    const int parent = bones[b].parent;
    const glm::dmat4 local =
        parent >= 0 ? glm::inverse(rigid[size_t(parent)]) * rigid[b] : rigid[b];
    poses[b].position = glm::vec3(local[3]);
    poses[b].rotation = matrix_to_euler(glm::mat3(glm::dmat3(local)));
  }
  return poses;
}

} // namespace gb::assimp_in

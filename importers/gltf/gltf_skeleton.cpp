// Which nodes become bones, and the bones' rest and bind poses.
#include "importers/gltf/gltf_internal.h"

#include <set>

namespace gb::gltf_in {
namespace {

bool has_skinned_mesh(const Context& ctx) {
  for (const tinygltf::Node& node : ctx.model.nodes)
    if (node.mesh >= 0 && node.skin >= 0) return true;
  return !ctx.model.skins.empty();
}

void mark_joints(const Context& ctx, std::vector<bool>& marked) {
  for (size_t s = 0; s < ctx.model.skins.size(); ++s)
    for (int joint : ctx.model.skins[s].joints) {
      if (joint < 0 || size_t(joint) >= marked.size())
        ctx.fail("skin " + std::to_string(s) + ": joint node " + std::to_string(joint) +
                 " does not exist");
      marked[size_t(joint)] = true;
    }
}

int nearest_marked(const NodeTree& tree, const std::vector<bool>& marked, int node) {
  while (node >= 0 && !marked[size_t(node)]) node = tree.parent[size_t(node)];
  return node;
}

// Nodes between two bones are needed for the tree; nodes above the top bones are not (their
// transforms fold into the root bones).
void mark_between(const NodeTree& tree, std::vector<bool>& marked) {
  const std::vector<bool> before = marked;
  for (size_t n = 0; n < marked.size(); ++n) {
    if (!before[n]) continue;
    const int above = nearest_marked(tree, before, tree.parent[n]);
    for (int p = tree.parent[n]; p >= 0 && p != above; p = tree.parent[size_t(p)])
      if (above >= 0) marked[size_t(p)] = true;
  }
}

void mark_with_ancestors(const NodeTree& tree, std::vector<bool>& marked, int node) {
  for (; node >= 0; node = tree.parent[size_t(node)]) marked[size_t(node)] = true;
}

} // namespace

Skeleton choose_bones(Context& ctx, const NodeTree& tree) {
  const auto& nodes = ctx.model.nodes;
  std::vector<bool> marked(nodes.size(), false);
  if (has_skinned_mesh(ctx)) {
    mark_joints(ctx, marked);
    // An unskinned mesh outside every joint hierarchy gets a bone of its own.
    for (size_t n = 0; n < nodes.size(); ++n)
      if (nodes[n].mesh >= 0 && nodes[n].skin < 0 && nearest_marked(tree, marked, int(n)) < 0)
        marked[n] = true;
    mark_between(tree, marked);
  } else {
    // No skin: every mesh node and its ancestors, so that node animations survive.
    for (size_t n = 0; n < nodes.size(); ++n)
      if (nodes[n].mesh >= 0) mark_with_ancestors(tree, marked, int(n));
  }
  Skeleton skeleton;
  skeleton.bone_of_node.assign(nodes.size(), -1);
  skeleton.bind_bone_of_node.assign(nodes.size(), -1);
  for (int node : tree.order) {
    if (!marked[size_t(node)]) continue;
    skeleton.bone_of_node[size_t(node)] = int(skeleton.node_of_bone.size());
    skeleton.node_of_bone.push_back(node);
  }
  for (size_t n = 0; n < nodes.size(); ++n) {
    const int bind = nearest_marked(tree, marked, int(n));
    skeleton.bind_bone_of_node[n] = bind >= 0 ? skeleton.bone_of_node[size_t(bind)] : -1;
  }
  return skeleton;
}

std::vector<Bone> make_bones(Context& ctx, const NodeTree& tree, const Skeleton& skeleton) {
  std::vector<Bone> bones;
  std::set<std::string> names;
  for (int node : skeleton.node_of_bone) {
    Bone bone;
    bone.name = ctx.model.nodes[size_t(node)].name;
    if (bone.name.empty()) bone.name = "node" + std::to_string(node);
    // Half-Life finds bones by name, so a repeated name is made unique.
    if (!names.insert(bone.name).second) {
      ctx.warn("node " + std::to_string(node) + ": bone name '" + bone.name + "' repeats; renamed");
      bone.name += "_node" + std::to_string(node);
      names.insert(bone.name);
    }
    if (bone.name == "neutral_bone")
      ctx.warn("node " + std::to_string(node) +
               ": Blender's 'neutral_bone' (weights of unassigned vertices) kept as a bone");
    int parent = tree.parent[size_t(node)];
    while (parent >= 0 && skeleton.bone_of_node[size_t(parent)] < 0)
      parent = tree.parent[size_t(parent)];
    bone.parent = parent >= 0 ? skeleton.bone_of_node[size_t(parent)] : -1;
    bones.push_back(std::move(bone));
  }
  const std::vector<BonePose> rest = bone_poses(ctx, tree, skeleton, bones, tree.rest);
  for (size_t b = 0; b < bones.size(); ++b) bones[b].rest = rest[b];
  return bones;
}

std::vector<BonePose> bone_poses(Context& ctx, const NodeTree& tree, const Skeleton& skeleton,
                                 const std::vector<Bone>& bones, const std::vector<Trs>& locals) {
  const std::vector<glm::mat4> world = world_matrices(tree, locals);
  std::vector<BonePose> poses(bones.size());
  bool scaled = false;
  for (size_t b = 0; b < bones.size(); ++b) {
    const glm::mat4& w = world[size_t(skeleton.node_of_bone[b])];
    const int parent = bones[b].parent;
    const glm::mat4 local =
        parent >= 0 ? glm::inverse(world[size_t(skeleton.node_of_bone[size_t(parent)])]) * w : w;
    poses[b] = pose_of_matrix(local, &scaled);
  }
  if (scaled)
    ctx.warn_once("scale", "node scale (or mirroring) dropped from bone poses: Half-Life bones "
                           "carry rotation and translation only");
  return poses;
}

std::vector<BonePose> bind_pose_of_skin(Context& ctx, const NodeTree& tree,
                                        const Skeleton& skeleton, const std::vector<Bone>& bones,
                                        int skin_index) {
  const tinygltf::Skin& skin = ctx.model.skins[size_t(skin_index)];
  const std::string what = "inverseBindMatrices of skin " + std::to_string(skin_index);
  std::vector<glm::mat4> ibm(skin.joints.size(), glm::mat4(1.0f));
  if (skin.inverseBindMatrices >= 0) {
    const AccessorData data = read_accessor(ctx, skin.inverseBindMatrices, what);
    if (data.components != 16 || data.count < skin.joints.size())
      ctx.fail(what + ": expected " + std::to_string(skin.joints.size()) + " MAT4, found " +
               std::to_string(data.count) + " elements of " + std::to_string(data.components));
    for (size_t j = 0; j < ibm.size(); ++j)
      for (int i = 0; i < 16; ++i) ibm[j][i / 4][i % 4] = float(data.at(j, i));
  }
  // Bind worlds: joints from their IBM, other bones follow their parent at their rest local.
  std::vector<glm::mat4> bind(bones.size());
  std::vector<bool> is_joint(bones.size(), false);
  for (size_t j = 0; j < skin.joints.size(); ++j) {
    const int b = skeleton.bone_of_node[size_t(skin.joints[j])];
    bind[size_t(b)] = glm::inverse(ibm[j]);
    is_joint[size_t(b)] = true;
  }
  const std::vector<glm::mat4> rest_world = world_matrices(tree, tree.rest);
  std::vector<BonePose> poses(bones.size());
  bool scaled = false;
  for (size_t b = 0; b < bones.size(); ++b) {
    const int parent = bones[b].parent;
    if (!is_joint[b]) {
      const glm::mat4& w = rest_world[size_t(skeleton.node_of_bone[b])];
      const glm::mat4 local =
          parent >= 0 ? glm::inverse(rest_world[size_t(skeleton.node_of_bone[size_t(parent)])]) * w
                      : w;
      bind[b] = parent >= 0 ? bind[size_t(parent)] * local : local;
    }
    poses[b] = pose_of_matrix(parent >= 0 ? glm::inverse(bind[size_t(parent)]) * bind[b] : bind[b],
                              &scaled);
  }
  if (scaled) ctx.warn_once("bind scale", what + ": scale in the bind pose dropped");
  return poses;
}

} // namespace gb::gltf_in

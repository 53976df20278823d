// Assimp's node hierarchy as flat arrays: parent-first order, local and world transforms.
#include "importers/assimp/assimp_internal.h"

namespace gb::assimp_in {
namespace {

void visit(const aiNode* node, int parent, NodeTree& tree) {
  const int index = int(tree.nodes.size());
  tree.nodes.push_back(node);
  tree.parent.push_back(parent);
  tree.rest.push_back(matrix_of(node->mTransformation));
  tree.by_name.try_emplace(node->mName.C_Str(), index);
  for (unsigned c = 0; c < node->mNumChildren; ++c) visit(node->mChildren[c], index, tree);
}

} // namespace

NodeTree build_tree(const aiScene& scene) {
  NodeTree tree;
  visit(scene.mRootNode, -1, tree); // ValidateDataStructure refused cycles and shared children
  return tree;
}

std::vector<glm::dmat4> world_matrices(const NodeTree& tree,
                                       const std::vector<glm::dmat4>& locals) {
  std::vector<glm::dmat4> world(locals.size());
  for (size_t n = 0; n < locals.size(); ++n) {
    const int parent = tree.parent[n];
    world[n] = parent >= 0 ? world[size_t(parent)] * locals[n] : locals[n];
  }
  return world;
}

} // namespace gb::assimp_in

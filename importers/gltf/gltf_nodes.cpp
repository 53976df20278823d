// The node hierarchy: parents, a parent-first order, local and world transforms.
#include "importers/gltf/gltf_internal.h"

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

namespace gb::gltf_in {
namespace {

Trs trs_of_node(const tinygltf::Node& node) {
  Trs trs;
  if (node.matrix.size() == 16) {
    glm::mat4 m;
    for (int i = 0; i < 16; ++i) m[i / 4][i % 4] = float(node.matrix[size_t(i)]);
    trs.translation = glm::vec3(m[3]);
    glm::mat3 r(m);
    for (int c = 0; c < 3; ++c) {
      trs.scale[c] = glm::length(r[c]);
      if (trs.scale[c] > 0.0f) r[c] /= trs.scale[c];
    }
    // A mirroring matrix: put the reflection in one scale axis so that r is a rotation.
    if (glm::determinant(r) < 0.0f) {
      trs.scale.x = -trs.scale.x;
      r[0] = -r[0];
    }
    trs.rotation = glm::normalize(glm::quat_cast(r));
    return trs;
  }
  if (node.translation.size() == 3)
    trs.translation = {float(node.translation[0]), float(node.translation[1]),
                       float(node.translation[2])};
  if (node.rotation.size() == 4)
    trs.rotation = glm::normalize(glm::quat(float(node.rotation[3]), float(node.rotation[0]),
                                            float(node.rotation[1]), float(node.rotation[2])));
  if (node.scale.size() == 3)
    trs.scale = {float(node.scale[0]), float(node.scale[1]), float(node.scale[2])};
  return trs;
}

void visit(Context& ctx, NodeTree& tree, int node, std::vector<uint8_t>& state) {
  // state: 0 = unseen, 1 = on the current path, 2 = done
  if (state[size_t(node)] == 1) ctx.fail("node " + std::to_string(node) + " is its own ancestor");
  if (state[size_t(node)] == 2) return;
  state[size_t(node)] = 1;
  tree.order.push_back(node);
  for (int child : ctx.model.nodes[size_t(node)].children) visit(ctx, tree, child, state);
  state[size_t(node)] = 2;
}

// Euler angles of R = Rz(c) Ry(b) Rx(a) (core/math.h's convention) that stay consistent near
// gimbal lock: c is solved from entries given a (M. Day, "Extracting Euler angles from a
// rotation matrix"), so noise in a is absorbed by c and the rebuilt matrix matches. Extracting
// a and c independently (core's matrix_to_euler) turns float noise near b = +-90 degrees into
// 1e-4 rad errors, which CesiumMan's root shows.
glm::vec3 stable_euler(const glm::dmat3& m) {
  // glm is column-major: m[col][row]
  const double a = std::atan2(m[1][2], m[2][2]);
  const double b = std::atan2(-m[0][2], std::hypot(m[1][2], m[2][2]));
  const double sa = std::sin(a), ca = std::cos(a);
  const double c = std::atan2(sa * m[2][0] - ca * m[1][0], ca * m[1][1] - sa * m[2][1]);
  return glm::vec3(float(a), float(b), float(c));
}

} // namespace

NodeTree build_tree(Context& ctx) {
  const auto& nodes = ctx.model.nodes;
  NodeTree tree;
  tree.parent.assign(nodes.size(), -1);
  for (size_t n = 0; n < nodes.size(); ++n) {
    for (int child : nodes[n].children) {
      if (child < 0 || size_t(child) >= nodes.size())
        ctx.fail("node " + std::to_string(n) + ": child " + std::to_string(child) +
                 " does not exist (" + std::to_string(nodes.size()) + " nodes)");
      if (tree.parent[size_t(child)] >= 0 || size_t(child) == n)
        ctx.fail("node " + std::to_string(child) + " has more than one parent");
      tree.parent[size_t(child)] = int(n);
    }
  }
  std::vector<uint8_t> state(nodes.size(), 0);
  for (size_t n = 0; n < nodes.size(); ++n)
    if (tree.parent[n] < 0) visit(ctx, tree, int(n), state);
  // Nodes left unvisited sit on a cycle without a root.
  if (tree.order.size() != nodes.size()) ctx.fail("the node hierarchy has a cycle");
  for (const tinygltf::Node& node : nodes) tree.rest.push_back(trs_of_node(node));
  return tree;
}

glm::mat4 trs_matrix(const Trs& trs) {
  glm::mat4 m = glm::mat4_cast(trs.rotation);
  m[0] *= trs.scale.x;
  m[1] *= trs.scale.y;
  m[2] *= trs.scale.z;
  m[3] = glm::vec4(trs.translation, 1.0f);
  return m;
}

std::vector<glm::mat4> world_matrices(const NodeTree& tree, const std::vector<Trs>& locals) {
  std::vector<glm::mat4> world(locals.size(), glm::mat4(1.0f));
  for (int node : tree.order) {
    const glm::mat4 local = trs_matrix(locals[size_t(node)]);
    const int parent = tree.parent[size_t(node)];
    world[size_t(node)] = parent >= 0 ? world[size_t(parent)] * local : local;
  }
  return world;
}

BonePose pose_of_matrix(const glm::mat4& m, bool* scaled) {
  glm::mat3 r(m);
  for (int c = 0; c < 3; ++c) {
    const float length = glm::length(r[c]);
    if (std::abs(length - 1.0f) > 1e-3f && scaled) *scaled = true;
    if (length > 0.0f) r[c] /= length;
  }
  if (glm::determinant(r) < 0.0f) {
    if (scaled) *scaled = true;
    r[0] = -r[0];
  }
  // Re-orthogonalise through a quaternion so that shear or rounding leaves a proper rotation.
  const glm::dquat q = glm::normalize(glm::quat_cast(glm::dmat3(r)));
  BonePose pose;
  pose.position = glm::vec3(m[3]);
  pose.rotation = stable_euler(glm::mat3_cast(q));
  return pose;
}

} // namespace gb::gltf_in

// Bones as a node tree, attachments as bone children, and the one skin.
#include "exporters/gltf/gltf_steps.h"

#include <glm/gtc/matrix_inverse.hpp>

namespace gb::gltf {
namespace {

Json node_trs(const std::string& name, const NodePose& pose) {
  Json node = Json::object();
  node["name"] = name;
  node["rotation"] = {pose.rotation.x, pose.rotation.y, pose.rotation.z, pose.rotation.w};
  node["translation"] = {pose.translation.x, pose.translation.y, pose.translation.z};
  return node;
}

void add_child(Json& node, int child) {
  if (!node.contains("children")) node["children"] = Json::array();
  node["children"].push_back(child);
}

// Attachment nodes after the bones; extras keep the index and bone so importers find them.
void write_attachments(Document& doc, const Scene& converted) {
  const auto& attachments = converted.game.attachments;
  for (size_t i = 0; i < attachments.size(); ++i) {
    int bone = find_bone_ignore_case(converted, attachments[i].bone);
    if (bone < 0) continue; // no parent to hang it on; the scene extras still list it
    Json node = Json::object();
    node["name"] =
        attachments[i].name.empty() ? "attachment" + std::to_string(i) : attachments[i].name;
    const glm::vec3& o = attachments[i].origin;
    node["translation"] = {o.x, o.y, o.z};
    node["extras"] = {{"attachment", i}, {"bone", attachments[i].bone}};
    int index = append(doc, "nodes", std::move(node));
    add_child(doc.root["nodes"][size_t(bone)], index);
  }
}

} // namespace

int write_skeleton(Document& doc, const Scenes& scenes) {
  const auto& bones = scenes.converted.bones;
  if (bones.empty()) return -1;
  std::vector<NodePose> rest = rest_node_poses(scenes);
  for (size_t b = 0; b < bones.size(); ++b) {
    Json node = node_trs(bones[b].name, rest[b]);
    if (bones[b].helper) node["extras"] = {{"helper", true}};
    append(doc, "nodes", std::move(node));
  }
  Json root = Json::object();
  const std::string& model = scenes.source.game.model_name;
  root["name"] = model.empty() ? std::string("skeleton") : model;
  for (size_t b = 0; b < bones.size(); ++b) {
    int parent = bones[b].parent;
    if (parent >= 0 && size_t(parent) < b)
      add_child(doc.root["nodes"][size_t(parent)], int(b));
    else
      add_child(root, int(b));
  }
  write_attachments(doc, scenes.converted);
  return append(doc, "nodes", std::move(root));
}

int write_skin(Document& doc, const Scenes& scenes, int skeleton_root) {
  const auto& bones = scenes.converted.bones;
  if (bones.empty()) return -1;
  std::vector<glm::mat4> world = node_world_matrices(bones, rest_node_poses(scenes));
  std::vector<float> inverse_binds;
  inverse_binds.reserve(bones.size() * 16);
  Json joints = Json::array();
  for (size_t b = 0; b < bones.size(); ++b) {
    // affineInverse keeps the last row exactly (0, 0, 0, 1), as glTF requires.
    glm::mat4 inverse = glm::affineInverse(world[b]);
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) inverse_binds.push_back(inverse[c][r]);
    joints.push_back(b);
  }
  Json skin = Json::object();
  skin["inverseBindMatrices"] = add_mat4(doc, inverse_binds);
  skin["joints"] = std::move(joints);
  skin["skeleton"] = skeleton_root;
  return append(doc, "skins", std::move(skin));
}

} // namespace gb::gltf

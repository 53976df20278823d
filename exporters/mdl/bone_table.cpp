// Bone table (studiomdl-behaviour.md §8): which scene bones the model keeps, under which name,
// with which default pose.
#include "core/error.h"
#include "core/math.h"
#include "core/strings.h"
#include "exporters/mdl/sequence_steps.h"
#include "formats/mdl/mdl_layout.h"

#include <string>
#include <vector>

namespace gb::compile {
namespace {

// A reference mesh as a body model uses it: the scale its vertices and bones get.
struct MeshUse {
  int mesh = -1;
  float scale = 1.0f;
};

// Body models in QC order; without body parts every mesh counts, unscaled.
std::vector<MeshUse> meshes_in_use(const Scene& scene) {
  std::vector<MeshUse> uses;
  for (const BodyPart& part : scene.game.body_parts)
    for (const BodyModel& model : part.models)
      if (model.mesh >= 0 && size_t(model.mesh) < scene.meshes.size())
        uses.push_back({model.mesh, model.scale});
  if (scene.game.body_parts.empty())
    for (size_t i = 0; i < scene.meshes.size(); ++i) uses.push_back({int(i), 1.0f});
  return uses;
}

// Marks `bone` and all its ancestors in `used`.
void mark_with_ancestors(const Scene& scene, int bone, std::vector<uint8_t>& used) {
  for (int b = bone; b >= 0 && !used[size_t(b)]; b = scene.bones[size_t(b)].parent)
    used[size_t(b)] = 1;
}

// Bones a mesh's vertices reference, with their ancestors.
std::vector<uint8_t> bones_used_by_mesh(const Scene& scene, const CompileOptions& options,
                                        int mesh_index) {
  const Mesh& mesh = scene.meshes[size_t(mesh_index)];
  std::vector<uint8_t> used(scene.bones.size(), 0);
  for (const Triangle& triangle : mesh.triangles)
    for (const Vertex& vertex : triangle.corners) {
      if (vertex.bone < 0 || size_t(vertex.bone) >= scene.bones.size())
        fail_in_file(options.source_name, "reference mesh \"" + mesh.name +
                                              "\" binds a vertex to bone " +
                                              std::to_string(vertex.bone) + ", the skeleton has " +
                                              std::to_string(scene.bones.size()) + " bones");
      mark_with_ancestors(scene, vertex.bone, used);
    }
  return used;
}

// The name a scene bone gets: the first $renamebone rule matching it exactly (not chained).
std::string renamed(const Scene& scene, const std::string& name) {
  for (const BoneRename& rule : scene.game.renamed_bones)
    if (rule.from == name) return rule.to;
  return name;
}

// Scene bone called `name` (case ignored), trying the renamed names first.
int find_scene_bone(const Scene& scene, const std::string& name) {
  for (size_t i = 0; i < scene.bones.size(); ++i)
    if (equals_ignore_case(renamed(scene, scene.bones[i].name), name)) return int(i);
  return find_bone_ignore_case(scene, name);
}

// Bones the QC's links name, with what names them (for the "kept" message).
struct LinkedBone {
  std::string bone;
  std::string what;
};

std::vector<LinkedBone> linked_bones(const GameData& game) {
  std::vector<LinkedBone> links;
  for (size_t i = 0; i < game.attachments.size(); ++i)
    links.push_back({game.attachments[i].bone, "attachment " + std::to_string(i)});
  for (const Hitbox& box : game.hitboxes) links.push_back({box.bone, "$hbox"});
  for (const HitGroup& group : game.hit_groups) links.push_back({group.bone, "$hgroup"});
  for (const Controller& controller : game.controllers)
    links.push_back({controller.bone, "controller " + std::to_string(controller.channel)});
  return links;
}

// Keeps the bones links name although no vertex uses them (§17: Valve would drop them and
// then fail with "unknown attachment link"). Unknown names are left to compile_links.
void keep_linked_bones(const Scene& scene, std::vector<uint8_t>& used,
                       std::vector<std::string>* messages) {
  for (const LinkedBone& link : linked_bones(scene.game)) {
    const int bone = find_scene_bone(scene, link.bone);
    if (bone < 0 || used[size_t(bone)]) continue;
    mark_with_ancestors(scene, bone, used);
    if (messages)
      messages->push_back("bone \"" + scene.bones[size_t(bone)].name + "\" kept for " + link.what +
                          ": Valve's studiomdl would drop it");
  }
}

// The default pose of a kept bone: from the reference mesh of the first body model that uses
// it (its bind pose when it has one), positions times that model's scale, mirrored, wrapped.
std::array<float, 6> default_value(const Scene& scene, int bone, const MeshUse* use,
                                   float fallback_scale, bool mirrored) {
  BonePose pose = scene.bones[size_t(bone)].rest;
  float scale = fallback_scale;
  if (use) {
    const Mesh& mesh = scene.meshes[size_t(use->mesh)];
    if (mesh.bind_pose.size() == scene.bones.size()) pose = mesh.bind_pose[size_t(bone)];
    scale = use->scale;
  }
  glm::vec3 position = pose.position * scale;
  if (mirrored) position = -position;
  return {position.x,
          position.y,
          position.z,
          wrap_angle(pose.rotation.x),
          wrap_angle(pose.rotation.y),
          wrap_angle(pose.rotation.z)};
}

void check_bone_count(const CompileOptions& options, size_t count) {
  if (count > size_t(options.limits.bones))
    fail_in_file(options.source_name, "model uses " + std::to_string(count) +
                                          " bones, the engine allows " +
                                          std::to_string(options.limits.bones) +
                                          ": remove unused bones or split the model");
}

void check_unique_names(const CompileOptions& options, const BoneTable& table) {
  for (size_t i = 0; i < table.bones.size(); ++i)
    for (size_t j = 0; j < i; ++j)
      if (table.bones[i].name == table.bones[j].name)
        fail_in_file(options.source_name, "two bones are both called \"" + table.bones[i].name +
                                              "\" after $renamebone: rename only one of them");
}

// Table order (§8.3): body models in QC order, each appending the bones it uses that are not in
// the table yet (scene order within a model, so parents come first); then the bones kept for
// links. Valve's order, which is not the scene's when a later model introduces a bone that an
// earlier SMD only listed.
struct TableOrder {
  std::vector<int> bones;     // scene bone per compiled bone
  std::vector<int> first_use; // per scene bone: index into the mesh uses, -1 = none
};

TableOrder table_order(const Scene& scene, const CompileOptions& options,
                       const std::vector<MeshUse>& uses, std::vector<std::string>* messages) {
  TableOrder order;
  order.first_use.assign(scene.bones.size(), -1);
  std::vector<uint8_t> in_table(scene.bones.size(), 0);
  auto append_marked = [&](const std::vector<uint8_t>& marked, int use) {
    for (size_t b = 0; b < marked.size(); ++b)
      if (marked[b] && !in_table[b]) {
        in_table[b] = 1;
        order.first_use[b] = use;
        order.bones.push_back(int(b));
      }
  };
  for (size_t u = 0; u < uses.size(); ++u)
    append_marked(bones_used_by_mesh(scene, options, uses[u].mesh), int(u));
  std::vector<uint8_t> kept = in_table;
  keep_linked_bones(scene, kept, messages);
  append_marked(kept, -1);
  return order;
}

} // namespace

std::vector<uint8_t> mirrored_scene_bones(const Scene& scene) {
  std::vector<uint8_t> mirrored(scene.bones.size(), 0);
  for (size_t i = 0; i < scene.bones.size(); ++i) {
    const int parent = scene.bones[i].parent;
    bool named = false;
    for (const std::string& name : scene.game.mirror_bones)
      named = named || name == scene.bones[i].name;
    mirrored[i] = named || (parent >= 0 && size_t(parent) < i && mirrored[size_t(parent)]);
  }
  return mirrored;
}

int find_compiled_bone(const Scene& scene, const BoneTable& table, const std::string& name) {
  for (size_t i = 0; i < table.bones.size(); ++i)
    if (equals_ignore_case(table.bones[i].name, name)) return int(i);
  const int scene_bone = find_bone_ignore_case(scene, name);
  if (scene_bone < 0 || size_t(scene_bone) >= table.scene_to_compiled.size()) return -1;
  return table.scene_to_compiled[size_t(scene_bone)];
}

BoneTable build_bone_table(const Scene& scene, const CompileOptions& options,
                           std::vector<std::string>* messages) {
  const std::vector<MeshUse> uses = meshes_in_use(scene);
  const TableOrder order = table_order(scene, options, uses, messages);
  const std::vector<uint8_t> mirrored = mirrored_scene_bones(scene);
  const float fallback_scale = uses.empty() ? 1.0f : uses.front().scale;
  BoneTable table;
  table.scene_to_compiled.assign(scene.bones.size(), -1);
  for (const int b : order.bones) {
    const Bone& source = scene.bones[size_t(b)];
    compiled::Bone bone;
    bone.name = renamed(scene, source.name);
    bone.parent = source.parent >= 0 ? table.scene_to_compiled[size_t(source.parent)] : -1;
    const int use_index = order.first_use[size_t(b)];
    const MeshUse* use = use_index >= 0 ? &uses[size_t(use_index)] : nullptr;
    bone.value = default_value(scene, b, use, fallback_scale, mirrored[size_t(b)] != 0);
    bone.scene_bone = b;
    table.scene_to_compiled[size_t(b)] = int(table.bones.size());
    table.bones.push_back(bone);
  }
  check_bone_count(options, table.bones.size());
  check_unique_names(options, table);
  return table;
}

int require_compiled_bone(const Scene& scene, const BoneTable& table, const CompileOptions& options,
                          const std::string& bone, const std::string& what) {
  const int index = find_compiled_bone(scene, table, bone);
  if (index < 0)
    fail_in_file(options.source_name, what + " names bone \"" + bone +
                                          "\", which the model does not have: check the name "
                                          "against the reference SMD's nodes");
  return index;
}

} // namespace gb::compile

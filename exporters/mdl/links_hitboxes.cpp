// Hitboxes (studiomdl-behaviour.md §9): explicit $hbox lines, or one box per bone grown from
// the bone-local vertices and the child bones' positions.
#include "core/error.h"
#include "exporters/mdl/sequence_steps.h"
#include "formats/mdl/mdl_layout.h"

#include <algorithm>

#include <cstdio>
#include <glm/common.hpp>

namespace gb::compile {
namespace {

constexpr float kMinimumThickness = 1.0f; // units, on every axis

// Hit group per compiled bone: its $hgroup, else its parent's, roots 0.
std::vector<int> hit_groups(const Scene& scene, const BoneTable& table,
                            const CompileOptions& options) {
  std::vector<int> own(table.bones.size(), -1);
  for (const HitGroup& group : scene.game.hit_groups)
    own[size_t(require_compiled_bone(scene, table, options, group.bone, "$hgroup"))] = group.group;
  std::vector<int> groups(table.bones.size(), 0);
  for (size_t b = 0; b < table.bones.size(); ++b) {
    const int parent = table.bones[b].parent;
    groups[b] = own[b] >= 0 ? own[b] : (parent >= 0 ? groups[size_t(parent)] : 0);
  }
  return groups;
}

// Per bone, a box containing its origin, its vertices and its children's origins.
struct Box {
  glm::vec3 min{0.0f}, max{0.0f};
  void grow(const glm::vec3& p) {
    min = glm::min(min, p);
    max = glm::max(max, p);
  }
};

std::vector<Box> bone_boxes(const compiled::Model& model) {
  std::vector<Box> boxes(model.bones.size());
  for (const compiled::BodyPart& part : model.body_parts)
    for (const compiled::SubModel& sub : part.models)
      for (size_t v = 0; v < sub.vertices.size() && v < sub.vertex_bones.size(); ++v)
        if (sub.vertex_bones[v] < boxes.size()) boxes[sub.vertex_bones[v]].grow(sub.vertices[v]);
  for (const compiled::Bone& bone : model.bones)
    if (bone.parent >= 0)
      boxes[size_t(bone.parent)].grow({bone.value[0], bone.value[1], bone.value[2]});
  return boxes;
}

bool thick_enough(const Box& box) {
  const glm::vec3 size = box.max - box.min;
  return size.x > kMinimumThickness && size.y > kMinimumThickness && size.z > kMinimumThickness;
}

void automatic_hitboxes(const std::vector<int>& groups, compiled::Model& model) {
  const std::vector<Box> boxes = bone_boxes(model);
  for (size_t b = 0; b < boxes.size(); ++b)
    if (thick_enough(boxes[b]))
      model.hitboxes.push_back({int(b), groups[b], boxes[b].min, boxes[b].max});
}

void explicit_hitboxes(const Scene& scene, const BoneTable& table, const CompileOptions& options,
                       compiled::Model& model) {
  for (const Hitbox& box : scene.game.hitboxes)
    model.hitboxes.push_back({require_compiled_bone(scene, table, options, box.bone, "$hbox"),
                              box.group, box.min, box.max});
}

// The `-h` line for one hitbox, two decimals as studiomdl prints it.
std::string hbox_line(const compiled::Hitbox& box, const compiled::Model& model) {
  char numbers[256];
  std::snprintf(numbers, sizeof numbers, " %.2f %.2f %.2f %.2f %.2f %.2f", double(box.min.x),
                double(box.min.y), double(box.min.z), double(box.max.x), double(box.max.y),
                double(box.max.z));
  return "$hbox " + std::to_string(box.group) + " \"" + model.bones[size_t(box.bone)].name + "\"" +
         numbers;
}

} // namespace

void compile_hitboxes(const Scene& scene, const BoneTable& table, const CompileOptions& options,
                      compiled::Model& model, std::vector<std::string>* messages) {
  model.hitboxes.clear();
  const std::vector<int> groups = hit_groups(scene, table, options);
  if (!scene.game.hitboxes.empty())
    explicit_hitboxes(scene, table, options, model);
  else
    automatic_hitboxes(groups, model);
  if (model.hitboxes.size() > size_t(options.limits.hitboxes))
    fail_in_file(options.source_name,
                 "model has " + std::to_string(model.hitboxes.size()) + " hitboxes, Xash allows " +
                     std::to_string(options.limits.hitboxes) + ": remove $hbox lines");
  if (options.print_hitboxes && messages && scene.game.hitboxes.empty())
    for (const compiled::Hitbox& box : model.hitboxes) messages->push_back(hbox_line(box, model));
}

} // namespace gb::compile

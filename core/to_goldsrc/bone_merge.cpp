#include "core/to_goldsrc/bone_merge.h"

#include "core/math.h"
#include "core/strings.h"

#include <algorithm>

namespace gb {
namespace {

BonePose compose(const BonePose& parent, const BonePose& child) {
  const glm::mat4 m = pose_matrix(parent) * pose_matrix(child);
  return {glm::vec3(m[3]), matrix_to_euler(glm::mat3(m))};
}

// Bone indices after `removed` is erased.
int remap(int index, int removed, int parent) {
  if (index == removed) return parent;
  return index > removed ? index - 1 : index;
}

void move_vertices(Scene& scene, int bone, int parent) {
  for (Mesh& mesh : scene.meshes)
    for (Triangle& t : mesh.triangles)
      for (Vertex& v : t.corners) {
        v.bone = remap(v.bone, bone, parent);
        std::vector<BoneWeight> merged;
        for (BoneWeight w : v.weights) {
          w.bone = remap(w.bone, bone, parent);
          auto same = std::find_if(merged.begin(), merged.end(),
                                   [&](const BoneWeight& m) { return m.bone == w.bone; });
          if (same != merged.end())
            same->weight += w.weight;
          else
            merged.push_back(w);
        }
        std::stable_sort(
            merged.begin(), merged.end(),
            [](const BoneWeight& a, const BoneWeight& b) { return a.weight > b.weight; });
        v.weights = std::move(merged);
      }
}

void compose_children(Scene& scene, int bone) {
  for (size_t c = 0; c < scene.bones.size(); ++c) {
    if (scene.bones[c].parent != bone) continue;
    scene.bones[c].rest = compose(scene.bones[size_t(bone)].rest, scene.bones[c].rest);
    for (Mesh& mesh : scene.meshes)
      if (mesh.bind_pose.size() == scene.bones.size())
        mesh.bind_pose[c] = compose(mesh.bind_pose[size_t(bone)], mesh.bind_pose[c]);
    for (Animation& a : scene.animations) {
      if (a.bone_count != int(scene.bones.size())) continue;
      const bool bone_present = a.bone_present.empty() || a.bone_present[size_t(bone)];
      const bool child_present = a.bone_present.empty() || a.bone_present[c];
      for (int f = 0; f < a.frame_count(); ++f) {
        const BonePose& bp = bone_present ? a.pose(f, bone) : scene.bones[size_t(bone)].rest;
        const BonePose& cp = child_present ? a.pose(f, int(c)) : scene.bones[c].rest;
        a.pose(f, int(c)) = compose(bp, cp);
      }
      if (!a.bone_present.empty()) a.bone_present[c] = bone_present || child_present;
    }
  }
}

void move_game_data(Scene& scene, int bone, int parent, std::vector<std::string>* report) {
  const std::string& name = scene.bones[size_t(bone)].name;
  const std::string parent_name = parent >= 0 ? scene.bones[size_t(parent)].name : "";
  const glm::mat4 m = pose_matrix(scene.bones[size_t(bone)].rest);
  for (Attachment& a : scene.game.attachments)
    if (equals_ignore_case(a.bone, name)) {
      a.bone = parent_name;
      a.origin = glm::vec3(m * glm::vec4(a.origin, 1.0f));
    }
  for (Hitbox& box : scene.game.hitboxes)
    if (equals_ignore_case(box.bone, name)) {
      glm::vec3 lo(INFINITY), hi(-INFINITY);
      for (int corner = 0; corner < 8; ++corner) {
        const glm::vec3 p{corner & 1 ? box.max.x : box.min.x, corner & 2 ? box.max.y : box.min.y,
                          corner & 4 ? box.max.z : box.min.z};
        const glm::vec3 q = glm::vec3(m * glm::vec4(p, 1.0f));
        lo = glm::min(lo, q);
        hi = glm::max(hi, q);
      }
      box = {box.group, parent_name, lo, hi};
    }
  for (HitGroup& g : scene.game.hit_groups)
    if (equals_ignore_case(g.bone, name)) g.bone = parent_name;
  for (Controller& c : scene.game.controllers)
    if (equals_ignore_case(c.bone, name)) {
      c.bone = parent_name;
      if (report)
        report->push_back("controller " + std::to_string(c.channel) + " now turns bone \"" +
                          parent_name + "\"");
    }
}

void erase_bone(Scene& scene, int bone, int parent) {
  const size_t count = scene.bones.size();
  for (Bone& b : scene.bones) b.parent = b.parent < 0 ? -1 : remap(b.parent, bone, parent);
  scene.bones.erase(scene.bones.begin() + bone);
  for (Mesh& mesh : scene.meshes)
    if (mesh.bind_pose.size() == count) mesh.bind_pose.erase(mesh.bind_pose.begin() + bone);
  for (Animation& a : scene.animations) {
    if (a.bone_count != int(count)) continue;
    std::vector<BonePose> poses;
    poses.reserve(size_t(a.frame_count()) * (count - 1));
    for (int f = 0; f < a.frame_count(); ++f)
      for (int b = 0; b < int(count); ++b)
        if (b != bone) poses.push_back(a.pose(f, b));
    a.poses = std::move(poses);
    if (!a.bone_present.empty()) a.bone_present.erase(a.bone_present.begin() + bone);
    a.bone_count = int(count) - 1;
  }
}

} // namespace

std::vector<uint8_t> bones_named_by_game_data(const Scene& scene) {
  std::vector<std::string> names;
  for (const Attachment& a : scene.game.attachments) names.push_back(a.bone);
  for (const Hitbox& h : scene.game.hitboxes) names.push_back(h.bone);
  for (const HitGroup& g : scene.game.hit_groups) names.push_back(g.bone);
  for (const Controller& c : scene.game.controllers) names.push_back(c.bone);
  std::vector<uint8_t> named(scene.bones.size(), 0);
  for (const std::string& name : names) {
    const int b = find_bone_ignore_case(scene, name);
    if (b >= 0) named[size_t(b)] = 1;
  }
  return named;
}

void merge_bone_into_parent(Scene& scene, int bone, std::vector<std::string>* report) {
  const int parent = scene.bones[size_t(bone)].parent;
  compose_children(scene, bone);
  move_vertices(scene, bone, parent);
  move_game_data(scene, bone, parent, report);
  erase_bone(scene, bone, parent);
}

} // namespace gb

#include "core/to_goldsrc/bone_limit.h"

#include "core/error.h"
#include "core/math.h"
#include "core/to_goldsrc/bone_merge.h"

#include <algorithm>
#include <cstdio>
#include <limits>

#include <glm/geometric.hpp>

namespace gb {
namespace {

constexpr int kMaxCostFrames = 256; // frames sampled evenly over all animations

std::vector<uint8_t> bones_carrying_vertices(const Scene& scene) {
  std::vector<uint8_t> used(scene.bones.size(), 0);
  for (const Mesh& mesh : scene.meshes)
    for (const Triangle& t : mesh.triangles)
      for (const Vertex& v : t.corners) {
        if (v.bone >= 0 && size_t(v.bone) < used.size()) used[size_t(v.bone)] = 1;
        for (const BoneWeight& w : v.weights)
          if (w.bone >= 0 && size_t(w.bone) < used.size() && w.weight > 0.0f)
            used[size_t(w.bone)] = 1;
      }
  return used;
}

// Local poses of every bone at each sampled frame, the rest pose first.
std::vector<std::vector<BonePose>> sampled_frames(const Scene& scene) {
  std::vector<std::vector<BonePose>> frames;
  std::vector<BonePose> rest;
  for (const Bone& b : scene.bones) rest.push_back(b.rest);
  frames.push_back(rest);
  size_t total = 0;
  for (const Animation& a : scene.animations)
    if (a.bone_count == int(scene.bones.size())) total += size_t(a.frame_count());
  const size_t step = std::max<size_t>(1, (total + kMaxCostFrames - 1) / kMaxCostFrames);
  size_t index = 0;
  for (const Animation& a : scene.animations) {
    if (a.bone_count != int(scene.bones.size())) continue;
    for (int f = 0; f < a.frame_count(); ++f, ++index) {
      if (index % step) continue;
      std::vector<BonePose> pose = rest;
      for (int b = 0; b < a.bone_count; ++b)
        if (a.bone_present.empty() || a.bone_present[size_t(b)]) pose[size_t(b)] = a.pose(f, b);
      frames.push_back(std::move(pose));
    }
  }
  return frames;
}

std::string error_text(const MergeCost& cost) {
  char text[96];
  std::snprintf(text, sizeof text, "mean error %.3f, max %.3f units", cost.mean, cost.max);
  return text;
}

} // namespace

void drop_unused_bones(Scene& scene, std::vector<std::string>* report) {
  std::vector<uint8_t> needed = bones_carrying_vertices(scene);
  const std::vector<uint8_t> named = bones_named_by_game_data(scene);
  for (size_t b = 0; b < needed.size(); ++b) needed[b] |= named[b];
  // Children follow their parents, so walking backwards marks every needed ancestor.
  for (size_t b = needed.size(); b-- > 0;)
    if (needed[b] && scene.bones[b].parent >= 0) needed[size_t(scene.bones[b].parent)] = 1;
  for (size_t b = needed.size(); b-- > 0;) {
    if (needed[b]) continue;
    if (report) report->push_back("bone \"" + scene.bones[b].name + "\" dropped: nothing uses it");
    merge_bone_into_parent(scene, int(b), report);
  }
}

std::vector<MergeCost> bone_merge_costs(const Scene& scene) {
  const size_t count = scene.bones.size();
  const std::vector<std::vector<BonePose>> frames = sampled_frames(scene);
  std::vector<std::vector<glm::mat4>> worlds;
  for (const std::vector<BonePose>& pose : frames)
    worlds.push_back(world_matrices(scene.bones, pose));
  std::vector<MergeCost> costs(count);
  std::vector<double> sums(count, 0.0);
  std::vector<size_t> samples(count, 0);
  for (const Mesh& mesh : scene.meshes) {
    if (mesh.bind_pose.size() != count) continue;
    std::vector<glm::mat4> unbind = world_matrices(scene.bones, mesh.bind_pose);
    for (glm::mat4& m : unbind) m = glm::inverse(m);
    for (const Triangle& t : mesh.triangles)
      for (const Vertex& v : t.corners) {
        const std::vector<BoneWeight> rigid{{v.bone, 1.0f}};
        for (const BoneWeight& w : v.weights.empty() ? rigid : v.weights) {
          const int parent = scene.bones[size_t(w.bone)].parent;
          if (parent < 0 || w.weight <= 0.0f) continue;
          const glm::vec4 in_bone = unbind[size_t(w.bone)] * glm::vec4(v.position, 1.0f);
          const glm::vec4 in_parent = unbind[size_t(parent)] * glm::vec4(v.position, 1.0f);
          MergeCost& cost = costs[size_t(w.bone)];
          for (const std::vector<glm::mat4>& world : worlds) {
            const double e =
                double(w.weight) * glm::distance(glm::vec3(world[size_t(w.bone)] * in_bone),
                                                 glm::vec3(world[size_t(parent)] * in_parent));
            sums[size_t(w.bone)] += e;
            cost.max = std::max(cost.max, e);
            ++samples[size_t(w.bone)];
          }
        }
      }
  }
  for (size_t b = 0; b < count; ++b) {
    costs[b].total = sums[b];
    costs[b].mean = samples[b] ? sums[b] / double(samples[b]) : 0.0;
  }
  return costs;
}

void merge_bones_to_limit(Scene& scene, int max_bones, const std::string& source,
                          std::vector<std::string>* report) {
  while (int(scene.bones.size()) > max_bones) {
    const std::vector<uint8_t> named = bones_named_by_game_data(scene);
    int best = -1;
    MergeCost best_cost{0.0, 0.0, std::numeric_limits<double>::infinity()};
    const std::vector<MergeCost> costs = bone_merge_costs(scene);
    for (int b = 0; b < int(scene.bones.size()); ++b) {
      if (scene.bones[size_t(b)].parent < 0 || named[size_t(b)]) continue;
      if (costs[size_t(b)].total < best_cost.total) best = b, best_cost = costs[size_t(b)];
    }
    if (best < 0)
      fail_in_file(source,
                   std::to_string(scene.bones.size()) +
                       " bones remain that are roots or carry game data; the engine allows " +
                       std::to_string(max_bones));
    if (report)
      report->push_back("bone \"" + scene.bones[size_t(best)].name + "\" merged into \"" +
                        scene.bones[size_t(scene.bones[size_t(best)].parent)].name + "\" to fit " +
                        std::to_string(max_bones) + " bones: " + error_text(best_cost));
    merge_bone_into_parent(scene, best, report);
  }
}

} // namespace gb

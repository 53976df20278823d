#include "tests/rigging/rig_test_scenes.h"

#include "core/math.h"

#include <algorithm>
#include <cmath>

namespace gb::test {
namespace {

constexpr int kSides = 8;
constexpr int kRings = 21; // z = 0, 1, ..., 20

Vertex ring_vertex(int ring, int side, const BendOptions& options) {
  const float angle = 2.0f * 3.14159265f * float(side) / float(kSides);
  Vertex v;
  v.position = glm::vec3(std::cos(angle), std::sin(angle), float(ring));
  v.normal = glm::vec3(std::cos(angle), std::sin(angle), 0.0f);
  v.uv = glm::vec2(float(side) / kSides, float(ring) / (kRings - 1));
  const float t =
      std::clamp((float(ring) - (10.0f - options.blend)) / (2.0f * options.blend), 0.0f, 1.0f);
  std::vector<BoneWeight> weights;
  if (t < 1.0f) weights.push_back({0, 1.0f - t});
  if (t > 0.0f) weights.push_back({1, t});
  if (options.lower_first) std::reverse(weights.begin(), weights.end());
  v.weights = weights;
  v.bone = weights.front().bone; // the first slot, as naive tools bind
  return v;
}

} // namespace

Scene make_bend_scene(const BendOptions& options) {
  Scene scene;
  scene.bones.push_back(Bone{"upper", -1, BonePose{}, false});
  scene.bones.push_back(Bone{"lower", 0, BonePose{glm::vec3(0, 0, 10), glm::vec3(0)}, false});
  scene.materials.push_back(Material{"skin.bmp"});
  Mesh mesh;
  mesh.name = "tube";
  mesh.bind_pose = {scene.bones[0].rest, scene.bones[1].rest};
  for (int r = 0; r + 1 < kRings; ++r)
    for (int s = 0; s < kSides; ++s) {
      const Vertex a = ring_vertex(r, s, options), b = ring_vertex(r, (s + 1) % kSides, options);
      const Vertex c = ring_vertex(r + 1, s, options),
                   d = ring_vertex(r + 1, (s + 1) % kSides, options);
      mesh.triangles.push_back(Triangle{0, {a, b, d}});
      mesh.triangles.push_back(Triangle{0, {a, d, c}});
    }
  scene.meshes.push_back(mesh);
  Animation bend;
  bend.name = "bend";
  bend.bone_count = 2;
  bend.bone_present = {1, 1};
  for (int f = 0; f < options.frames; ++f) {
    const float angle = 1.5707963f * float(f) / float(std::max(options.frames - 1, 1));
    bend.poses.push_back(scene.bones[0].rest);
    bend.poses.push_back(BonePose{glm::vec3(0, 0, 10), glm::vec3(angle, 0, 0)});
  }
  scene.animations.push_back(bend);
  return scene;
}

int add_bind_pose_animation(Scene& scene, int mesh) {
  Animation bind;
  bind.name = "bind";
  bind.bone_count = int(scene.bones.size());
  bind.bone_present.assign(scene.bones.size(), 1);
  bind.poses = scene.meshes.at(size_t(mesh)).bind_pose;
  scene.animations.push_back(bind);
  return int(scene.animations.size() - 1);
}

float max_rigid_displacement(const Scene& scene, int animation, int only_mesh) {
  const Animation& a = scene.animations.at(size_t(animation));
  std::vector<BonePose> pose(a.poses.begin(), a.poses.begin() + a.bone_count);
  const std::vector<glm::mat4> world = world_matrices(scene.bones, pose);
  float worst = 0.0f;
  for (size_t m = 0; m < scene.meshes.size(); ++m) {
    if (only_mesh >= 0 && size_t(only_mesh) != m) continue;
    const Mesh& mesh = scene.meshes[m];
    const std::vector<glm::mat4> bind = world_matrices(scene.bones, mesh.bind_pose);
    for (const Triangle& t : mesh.triangles)
      for (const Vertex& v : t.corners) {
        if (v.weights.empty()) continue;
        const glm::mat4 skin = world[size_t(v.bone)] * glm::inverse(bind[size_t(v.bone)]);
        worst =
            std::max(worst, glm::length(glm::vec3(skin * glm::vec4(v.position, 1)) - v.position));
      }
  }
  return worst;
}

double squared_error_over_frames(const Scene& scene, const Mesh& mesh, const Vertex& vertex,
                                 int bone) {
  std::vector<std::vector<BonePose>> frames;
  std::vector<BonePose> rest;
  for (const Bone& b : scene.bones) rest.push_back(b.rest);
  frames.push_back(rest);
  for (const Animation& a : scene.animations)
    for (int f = 0; f < a.frame_count(); ++f) {
      std::vector<BonePose> pose = rest;
      for (int b = 0; b < a.bone_count; ++b)
        if (a.bone_present[size_t(b)]) pose[size_t(b)] = a.pose(f, b);
      frames.push_back(pose);
    }
  const std::vector<glm::mat4> bind = world_matrices(scene.bones, mesh.bind_pose);
  const glm::vec4 p(vertex.position, 1.0f);
  double sum = 0.0;
  for (const std::vector<BonePose>& pose : frames) {
    const std::vector<glm::mat4> world = world_matrices(scene.bones, pose);
    auto moved = [&](int b) {
      return glm::vec3(world[size_t(b)] * glm::inverse(bind[size_t(b)]) * p);
    };
    glm::vec3 source(0.0f);
    float total = 0.0f;
    for (const BoneWeight& w : vertex.weights) total += w.weight;
    for (const BoneWeight& w : vertex.weights) source += w.weight / total * moved(w.bone);
    const glm::vec3 d = moved(bone) - source;
    sum += double(glm::dot(d, d));
  }
  return sum;
}

bool same_original_bones(const Scene& before, const Scene& after) {
  if (after.bones.size() < before.bones.size()) return false;
  return std::equal(before.bones.begin(), before.bones.end(), after.bones.begin());
}

} // namespace gb::test

// Restored LX motion makes a compiled walk walk: with the linear movement added back to the
// root, the lowest joint (the planted foot) stays in place between frames; without it, or
// with the axes turned the wrong way, it slides.
#include "core/file_source.h"
#include "exporters/gltf/gltf_writer.h"
#include "importers/mdl/mdl_reader.h"
#include "importers/mdl/mdl_to_scene.h"
#include "tests/gltf/gltf_read.h"
#include "tests/support/test_support.h"

#include <glm/gtc/quaternion.hpp>
#include <gtest/gtest.h>

namespace gb::test {
namespace {

// Model-space joint origins at every frame of `animation` (every bone keyed at every frame).
std::vector<std::vector<glm::vec3>> joint_origins(const tinygltf::Model& model,
                                                  const tinygltf::Animation& animation) {
  std::vector<std::vector<float>> translation(model.nodes.size()), rotation(model.nodes.size());
  for (const tinygltf::AnimationChannel& c : animation.channels) {
    auto& target = c.target_path == "translation" ? translation : rotation;
    target[size_t(c.target_node)] =
        accessor_floats(model, animation.samplers[size_t(c.sampler)].output);
  }
  const std::vector<int>& joints = model.skins.at(0).joints;
  std::vector<int> parent(model.nodes.size(), -1);
  for (size_t n = 0; n < model.nodes.size(); ++n)
    for (int child : model.nodes[n].children) parent[size_t(child)] = int(n);
  const size_t frames = translation[size_t(joints[0])].size() / 3;
  std::vector<std::vector<glm::vec3>> out(frames);
  for (size_t f = 0; f < frames; ++f) {
    std::vector<glm::mat4> world(joints.size());
    for (size_t j = 0; j < joints.size(); ++j) { // joints are the bones in order, parents first
      const float* t = &translation[j][f * 3];
      const float* r = &rotation[j][f * 4];
      glm::mat4 local = glm::mat4_cast(glm::quat(r[3], r[0], r[1], r[2]));
      local[3] = glm::vec4(t[0], t[1], t[2], 1.0f);
      const int p = parent[j];
      world[j] = (p >= 0 && size_t(p) < j) ? world[size_t(p)] * local : local;
      out[f].push_back(glm::vec3(world[j][3]));
    }
  }
  return out;
}

// Mean horizontal travel per frame of the lowest joint while it stays the lowest one.
float planted_slide(const std::filesystem::path& file, const std::string& name) {
  tinygltf::Model model;
  EXPECT_TRUE(load_gltf(file, model));
  for (const tinygltf::Animation& a : model.animations) {
    if (a.name != name) continue;
    auto origins = joint_origins(model, a);
    float slide = 0.0f;
    int steps = 0;
    size_t previous = SIZE_MAX;
    for (size_t f = 0; f < origins.size(); ++f) {
      size_t low = 0;
      for (size_t j = 1; j < origins[f].size(); ++j)
        if (origins[f][j].y < origins[f][low].y) low = j;
      if (low == previous) {
        glm::vec3 d = origins[f][low] - origins[f - 1][low];
        slide += std::hypot(d.x, d.z);
        ++steps;
      }
      previous = low;
    }
    return steps ? slide / float(steps) : -1.0f;
  }
  ADD_FAILURE() << "no animation " << name;
  return -1.0f;
}

TEST(GltfWalk, RestoredLinearMovementPlantsTheFoot) {
  GB_REQUIRE_CORPUS(corpus);
  const compiled::Model compiled =
      read_mdl(corpus / "reference-mdl/strooper.mdl", DiskFileSource());
  Scene scene = mdl_to_scene(compiled);
  int walk = -1;
  for (size_t s = 0; s < scene.game.sequences.size(); ++s)
    if (scene.game.sequences[s].name == "walk1") walk = int(s);
  ASSERT_GE(walk, 0);
  Sequence& sequence = scene.game.sequences[size_t(walk)];
  ASSERT_TRUE(sequence.motion & kMotionLX);
  // The compiled value, whether or not mdl_to_scene copies it yet.
  sequence.linear_movement = compiled.sequences[size_t(walk)].linear_movement;
  ASSERT_GT(sequence.linear_movement.x, 1.0f);
  const std::filesystem::path folder = scratch_dir("gltf_walk");
  write_gltf(scene, folder / "restored.glb", GltfWriteOptions{});
  write_gltf(scene, folder / "in_place.glb", GltfWriteOptions{0.0254, false});
  sequence.linear_movement = -sequence.linear_movement;
  write_gltf(scene, folder / "backwards.glb", GltfWriteOptions{});
  const float restored = planted_slide(folder / "restored.glb", "walk1");
  const float in_place = planted_slide(folder / "in_place.glb", "walk1");
  const float backwards = planted_slide(folder / "backwards.glb", "walk1");
  std::cout << "planted joint slide per frame (m): restored " << restored << ", in place "
            << in_place << ", backwards " << backwards << "\n";
  EXPECT_GE(restored, 0.0f);
  EXPECT_LT(restored, 0.25f * in_place);
  EXPECT_LT(in_place, backwards);
}

} // namespace
} // namespace gb::test

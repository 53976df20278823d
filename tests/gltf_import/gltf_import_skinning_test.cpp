// The scene's skinning reproduces glTF's: CesiumMan's vertices posed by animation frame 0
// through their weights (scene bind pose and bones) against linear blend skinning computed
// from the file's own joints, weights, inverse bind matrices and first animation keys.
#include "core/math.h"
#include "importers/gltf/gltf_reader.h"
#include "tests/gltf_import/gltf_import_support.h"
#include "tests/support/test_support.h"

#include <algorithm>
#include <cstring>

#include <gtest/gtest.h>

namespace gb::test {
namespace {

// glTF skinning of vertex v of `primitive`: sum w * world(joint) * IBM(joint) * v.
struct GltfSkin {
  std::vector<float> positions, weights;
  std::vector<uint32_t> joints, indices;
  std::vector<glm::mat4> joint_matrices;
  glm::vec3 skinned(uint32_t v) const {
    const glm::vec4 p(positions[v * 3], positions[v * 3 + 1], positions[v * 3 + 2], 1.0f);
    glm::vec3 sum(0.0f);
    float total = 0.0f;
    for (int i = 0; i < 4; ++i) total += weights[v * 4 + size_t(i)];
    for (int i = 0; i < 4; ++i)
      sum += weights[v * 4 + size_t(i)] / total *
             glm::vec3(joint_matrices[joints[v * 4 + size_t(i)]] * p);
    return sum;
  }
};

GltfSkin gltf_skin(const tinygltf::Model& model) {
  const tinygltf::Node& node = *std::find_if(model.nodes.begin(), model.nodes.end(),
                                             [](const auto& n) { return n.skin >= 0; });
  const tinygltf::Skin& skin = model.skins.at(size_t(node.skin));
  const auto& p = model.meshes.at(size_t(node.mesh)).primitives.at(0);
  GltfSkin s;
  s.positions = float_accessor(model, p.attributes.at("POSITION"));
  s.weights = float_accessor(model, p.attributes.at("WEIGHTS_0"));
  s.joints = uint_accessor(model, p.attributes.at("JOINTS_0"));
  s.indices = uint_accessor(model, p.indices);
  const std::vector<float> ibm = float_accessor(model, skin.inverseBindMatrices);
  const std::vector<glm::mat4> world = gltf_world_matrices_at_first_key(model, 0);
  for (size_t j = 0; j < skin.joints.size(); ++j) {
    glm::mat4 m;
    std::memcpy(&m[0][0], &ibm[j * 16], 64);
    s.joint_matrices.push_back(world[size_t(skin.joints[j])] * m);
  }
  return s;
}

TEST(GltfImportSkinning, CesiumManFrameZeroMatchesGltfSkinning) {
  GB_REQUIRE_CORPUS(corpus);
  const auto file = corpus / "gltf/CesiumMan/glTF/CesiumMan.gltf";
  const Scene scene = read_gltf(file, nullptr);
  const tinygltf::Model model = load_with_tinygltf(file);
  const GltfSkin skin = gltf_skin(model);
  ASSERT_EQ(scene.meshes.size(), 1u);
  ASSERT_EQ(scene.animations.size(), 1u);
  const Mesh& mesh = scene.meshes[0];
  ASSERT_EQ(mesh.triangles.size() * 3, skin.indices.size());
  float worst = 0.0f;
  for (size_t t = 0; t < mesh.triangles.size(); t += 7) // a spread sample keeps it fast
    for (size_t c = 0; c < 3; ++c) {
      const glm::vec3 expected = skin.skinned(skin.indices[t * 3 + c]);
      const glm::vec3 got =
          pose_vertex(scene, mesh, mesh.triangles[t].corners[c], scene.animations[0], 0);
      worst = std::max(worst, glm::length(got - expected));
    }
  EXPECT_LT(worst, 1e-4f);
}

// At the bind pose (no animation) a skinned vertex stays where the file puts it.
TEST(GltfImportSkinning, BindPoseKeepsVerticesInPlace) {
  GB_REQUIRE_CORPUS(corpus);
  const Scene scene = read_gltf(corpus / "gltf/Fox/Fox.glb", nullptr);
  const Mesh& mesh = scene.meshes.at(0);
  Animation bind;
  bind.bone_count = int(scene.bones.size());
  bind.poses = mesh.bind_pose;
  for (const Triangle& t : mesh.triangles)
    for (const Vertex& v : t.corners)
      ASSERT_LT(glm::length(pose_vertex(scene, mesh, v, bind, 0) - v.position), 1e-3f);
}

} // namespace
} // namespace gb::test

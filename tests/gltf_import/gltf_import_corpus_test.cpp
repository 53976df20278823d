// Every glTF sample of the corpus reads; counts match MANIFEST.md and the files' JSON.
#include "core/error.h"
#include "importers/gltf/gltf_reader.h"
#include "tests/gltf_import/gltf_import_support.h"
#include "tests/support/test_support.h"

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

namespace gb::test {
namespace {

Scene read(const std::filesystem::path& file, std::vector<std::string>* warnings = nullptr) {
  return read_gltf(file, warnings);
}

bool mentions(const std::vector<std::string>& warnings, const std::string& text) {
  return std::any_of(warnings.begin(), warnings.end(),
                     [&](const std::string& w) { return w.find(text) != std::string::npos; });
}

TEST(GltfImportCorpus, EveryFileLoads) {
  GB_REQUIRE_CORPUS(corpus);
  size_t files = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(corpus / "gltf")) {
    const std::string ext = entry.path().extension().string();
    if (ext != ".gltf" && ext != ".glb") continue;
    SCOPED_TRACE(entry.path().string());
    ++files;
    try {
      const Scene scene = read(entry.path());
      EXPECT_EQ(scene.coordinates.up, UpAxis::Y);
      EXPECT_EQ(scene.coordinates.metres_per_unit, 1.0);
      EXPECT_GT(triangle_count(scene), 0u);
      for (const Mesh& mesh : scene.meshes) EXPECT_EQ(mesh.bind_pose.size(), scene.bones.size());
    } catch (const std::exception& e) {
      ADD_FAILURE() << e.what();
    }
  }
  EXPECT_EQ(files, 9u);
}

TEST(GltfImportCorpus, CesiumMan) {
  GB_REQUIRE_CORPUS(corpus);
  const Scene scene = read(corpus / "gltf/CesiumMan/glTF/CesiumMan.gltf");
  EXPECT_EQ(scene.bones.size(), 19u); // skin joints
  ASSERT_EQ(scene.meshes.size(), 1u);
  EXPECT_EQ(triangle_count(scene), 4672u);
  ASSERT_EQ(scene.animations.size(), 1u);
  EXPECT_EQ(scene.animations[0].frame_count(), 61); // 0 .. 2 s at 30 fps
  ASSERT_EQ(scene.materials.size(), 1u);
  ASSERT_EQ(scene.images.size(), 1u);
  EXPECT_EQ(scene.images[0].name, "CesiumMan.jpg");
  EXPECT_EQ(scene.images[0].format, PixelFormat::Rgba8);
  EXPECT_EQ(scene.images[0].width, 1024);
  EXPECT_EQ(scene.images[0].pixels.size(), 1024u * 1024u * 4u);
  EXPECT_EQ(scene.materials[0].image, 0);
}

TEST(GltfImportCorpus, FoxHasThreeNamedAnimations) {
  GB_REQUIRE_CORPUS(corpus);
  const Scene scene = read(corpus / "gltf/Fox/Fox.glb");
  EXPECT_EQ(scene.bones.size(), 24u);
  ASSERT_EQ(scene.animations.size(), 3u);
  EXPECT_EQ(scene.animations[0].name, "Survey");
  EXPECT_EQ(scene.animations[1].name, "Walk");
  EXPECT_EQ(scene.animations[2].name, "Run");
  EXPECT_EQ(triangle_count(scene), 576u); // 1728 vertices, unindexed
  EXPECT_EQ(scene.images.size(), 1u);
  for (const Animation& a : scene.animations) {
    EXPECT_EQ(a.bone_count, 24);
    EXPECT_GT(a.frame_count(), 1);
  }
  // Parents precede children.
  for (size_t b = 0; b < scene.bones.size(); ++b) EXPECT_LT(scene.bones[b].parent, int(b));
}

TEST(GltfImportCorpus, RiggedSimple) {
  GB_REQUIRE_CORPUS(corpus);
  const Scene scene = read(corpus / "gltf/RiggedSimple/glTF/RiggedSimple.gltf");
  EXPECT_EQ(scene.bones.size(), 2u);
  EXPECT_EQ(triangle_count(scene), 188u);
  EXPECT_EQ(scene.animations.size(), 1u);
  EXPECT_EQ(scene.materials.size(), 1u);
  size_t blended = 0;
  for (const Triangle& t : scene.meshes.at(0).triangles)
    for (const Vertex& v : t.corners) blended += v.weights.size() == 2;
  EXPECT_GT(blended, 0u);
}

TEST(GltfImportCorpus, SparseValuesApplied) {
  GB_REQUIRE_CORPUS(corpus);
  const Scene scene = read(corpus / "gltf/SimpleSparseAccessor/glTF/SimpleSparseAccessor.gltf");
  // Vertex 8 is (1, 1, 0) in the base data and (1, 2, 0) after the sparse substitution.
  bool displaced = false, base = false;
  for (const Triangle& t : scene.meshes.at(0).triangles)
    for (const Vertex& v : t.corners) {
      displaced |= v.position == glm::vec3(1.0f, 2.0f, 0.0f);
      base |= v.position == glm::vec3(1.0f, 1.0f, 0.0f);
    }
  EXPECT_TRUE(displaced);
  EXPECT_FALSE(base);
  EXPECT_EQ(triangle_count(scene), 12u);
  ASSERT_EQ(scene.materials.size(), 1u); // the default material
  EXPECT_EQ(scene.materials[0].name, "default");
}

TEST(GltfImportCorpus, QuadSkinKeepsTenWeights) {
  GB_REQUIRE_CORPUS(corpus);
  std::vector<std::string> warnings;
  const Scene scene = read(corpus / "gltf/quad_skin/quad_skin.glb", &warnings);
  EXPECT_EQ(scene.bones.size(), 10u);
  EXPECT_EQ(triangle_count(scene), 2u);
  EXPECT_EQ(scene.materials.size(), 2u);
  size_t most = 0;
  for (const Triangle& t : scene.meshes.at(0).triangles)
    for (const Vertex& v : t.corners) {
      most = std::max(most, v.weights.size());
      float sum = 0.0f;
      for (const BoneWeight& w : v.weights) {
        EXPECT_GT(w.weight, 0.0f);
        EXPECT_GE(v.weights[0].weight, w.weight);
        sum += w.weight;
      }
      EXPECT_NEAR(sum, 1.0f, 1e-5f);
      EXPECT_EQ(v.bone, v.weights.at(0).bone); // the heaviest
    }
  EXPECT_EQ(most, 10u);
  // COLOR_0 is kept for core/textures to bake (issue #17).
  for (const Triangle& t : scene.meshes.at(0).triangles) EXPECT_TRUE(t.vertex_colored);
}

TEST(GltfImportCorpus, BoxAnimatedNodesBecomeBones) {
  GB_REQUIRE_CORPUS(corpus);
  const Scene scene = read(corpus / "gltf/BoxAnimated/glTF-Binary/BoxAnimated.glb");
  // No skin: both mesh nodes and their ancestors (node 0 -> 1 -> 2, node 3).
  EXPECT_EQ(scene.bones.size(), 4u);
  EXPECT_EQ(scene.meshes.size(), 2u);
  EXPECT_EQ(scene.materials.size(), 2u);
  ASSERT_EQ(scene.animations.size(), 1u);
  const Animation& a = scene.animations[0];
  EXPECT_GT(a.frame_count(), 2);
  int moving = 0;
  for (int b = 0; b < a.bone_count; ++b)
    moving += !(a.pose(0, b) == a.pose(a.frame_count() / 2, b));
  EXPECT_EQ(moving, 2); // one rotating, one translating node
  for (const Mesh& mesh : scene.meshes)
    for (const Triangle& t : mesh.triangles)
      for (const Vertex& v : t.corners) EXPECT_EQ(v.weights.size(), 1u);
}

TEST(GltfImportCorpus, TextureCoordinatesFlipped) {
  GB_REQUIRE_CORPUS(corpus);
  const auto file = corpus / "gltf/TextureCoordinateTest/glTF/TextureCoordinateTest.gltf";
  const Scene scene = read(file);
  EXPECT_EQ(scene.meshes.size(), 5u);
  EXPECT_EQ(scene.materials.size(), 5u);
  EXPECT_EQ(scene.images.size(), 1u);
  const tinygltf::Model model = load_with_tinygltf(file);
  // Scene mesh k is the k-th mesh node in depth-first order: here every node is a root.
  size_t checked = 0;
  std::vector<int> mesh_nodes;
  for (size_t n = 0; n < model.nodes.size(); ++n)
    if (model.nodes[n].mesh >= 0) mesh_nodes.push_back(int(n));
  ASSERT_EQ(mesh_nodes.size(), scene.meshes.size());
  for (size_t m = 0; m < scene.meshes.size(); ++m) {
    const auto found = model.nodes.begin() + mesh_nodes[m];
    const auto& p = model.meshes.at(size_t(found->mesh)).primitives.at(0);
    if (!p.attributes.count("TEXCOORD_0")) continue; // the back plane is untextured
    const std::vector<float> uv = float_accessor(model, p.attributes.at("TEXCOORD_0"));
    const std::vector<uint32_t> index = uint_accessor(model, p.indices);
    for (size_t t = 0; t < scene.meshes[m].triangles.size(); ++t)
      for (size_t c = 0; c < 3; ++c) {
        const uint32_t i = index[t * 3 + c];
        const glm::vec2 got = scene.meshes[m].triangles[t].corners[c].uv;
        EXPECT_FLOAT_EQ(got.x, uv[i * 2]);
        EXPECT_FLOAT_EQ(got.y, 1.0f - uv[i * 2 + 1]);
        ++checked;
      }
  }
  EXPECT_EQ(checked, 24u);
}

TEST(GltfImportCorpus, MorphCubeWarnsAndKeepsGeometry) {
  GB_REQUIRE_CORPUS(corpus);
  std::vector<std::string> warnings;
  const Scene scene =
      read(corpus / "gltf/AnimatedMorphCube/glTF/AnimatedMorphCube.gltf", &warnings);
  EXPECT_EQ(triangle_count(scene), 12u);
  EXPECT_TRUE(scene.animations.empty()); // only morph weights move
  EXPECT_TRUE(mentions(warnings, "morph targets dropped"));
}

TEST(GltfImportCorpus, SimpleSkinWithDataUris) {
  GB_REQUIRE_CORPUS(corpus);
  const Scene scene = read(corpus / "gltf/SimpleSkin/SimpleSkin.gltf");
  EXPECT_EQ(scene.bones.size(), 2u);
  EXPECT_EQ(triangle_count(scene), 8u);
  EXPECT_EQ(scene.animations.size(), 1u);
}

} // namespace
} // namespace gb::test

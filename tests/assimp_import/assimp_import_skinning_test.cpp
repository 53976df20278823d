// Skinned FBX: the scene's weights, bind poses and sampled animations reproduce Assimp's own
// linear blend skinning of the file (sum w * NodeWorld * mOffsetMatrix * v, computed in the
// test straight from Assimp's data), at the rest pose and at the first and last key of every
// animation, within 0.1 mm.
#include "importers/assimp/assimp_reader.h"
#include "tests/assimp_import/assimp_import_support.h"
#include "tests/support/test_support.h"

#include <algorithm>

#include <gtest/gtest.h>

namespace gb::test {
namespace {

namespace fs = std::filesystem;

struct SkinnedFile {
  std::string path; // below the corpus, or "fixtures/..." below the project
  FileFrame frame;
};

fs::path locate(const fs::path& corpus, const std::string& path) {
  return path.rfind("fixtures/", 0) == 0 ? source_dir() / path : corpus / path;
}

const std::vector<SkinnedFile>& skinned_files() {
  static const std::vector<SkinnedFile> files = {
      {"fbx/huesitos.fbx", {0, 1, 2, 0.01}},                          // Y up, cm
      {"fbx/maya_kenney_character_7700_binary.fbx", {0, 1, 2, 0.01}}, // Y up, cm
      {"fbx/max_transformed_skin_7500_binary.fbx", {0, 2, 4, 0.01}},  // Z up, -Y front, cm
      {"fbx/blender_279_sausage_7400_binary.fbx", {0, 1, 2, 1.0}},    // Y up, m
      {"fixtures/blender/character.fbx", {0, 1, 2, 0.01}},            // Y up, cm
  };
  return files;
}

TEST(AssimpImportSkinning, WeightsAreNormalisedAndTheBoneIsTheHeaviest) {
  GB_REQUIRE_CORPUS(corpus);
  const Scene scene = read_assimp(corpus / "fbx/maya_kenney_character_7700_binary.fbx");
  expect_valid_scene(scene, "kenney");
  size_t blended = 0, most = 0;
  for (const Triangle& t : scene.meshes.at(0).triangles)
    for (const Vertex& v : t.corners) {
      blended += v.weights.size() > 1;
      most = std::max(most, v.weights.size());
      const auto heaviest = std::max_element(
          v.weights.begin(), v.weights.end(),
          [](const BoneWeight& a, const BoneWeight& b) { return a.weight < b.weight; });
      EXPECT_EQ(v.bone, heaviest->bone);
    }
  EXPECT_GT(blended, 1000u);
  EXPECT_EQ(most, 4u); // the manifest: up to 4 influences per control point
}

TEST(AssimpImportSkinning, BindPoseReproducesTheVertices) {
  GB_REQUIRE_CORPUS(corpus);
  for (const SkinnedFile& f : skinned_files()) {
    SCOPED_TRACE(f.path);
    const fs::path file = locate(corpus, f.path);
    if (!fs::exists(file)) continue;
    const Scene scene = read_assimp(file);
    // Skinned with Mesh::bind_pose itself: the identity, whatever the poses hold.
    Animation bind;
    bind.bone_count = int(scene.bones.size());
    bind.bone_present.assign(scene.bones.size(), 1);
    bind.poses = scene.meshes.at(0).bind_pose;
    const std::vector<glm::vec3> stored = corner_positions(scene);
    const std::vector<glm::vec3> posed = posed_corners(scene, &bind, 0);
    for (size_t i = 0; i < stored.size(); ++i)
      ASSERT_LT(glm::distance(stored[i], posed[i]), 1e-4f) << "corner " << i;
    // Posed at the bones' rest poses, the vertices are where Assimp's skinning puts the file
    // at its rest pose (not the bind pose: Kenney's arms are down at rest, out at bind).
    const std::vector<glm::vec3> assimp = assimp_skinned(file, -1, false, f.frame);
    const std::vector<glm::vec3> rest = posed_corners(scene, nullptr, 0);
    EXPECT_LT(farthest_nearest(rest, assimp), 1e-4);
    EXPECT_LT(farthest_nearest(assimp, rest), 1e-4);
  }
}

TEST(AssimpImportSkinning, AnimationsMatchAssimpsSkinningAtTheirEnds) {
  GB_REQUIRE_CORPUS(corpus);
  for (const SkinnedFile& f : skinned_files()) {
    const fs::path file = locate(corpus, f.path);
    if (!fs::exists(file)) continue;
    const Scene scene = read_assimp(file);
    ASSERT_FALSE(scene.animations.empty()) << f.path;
    for (size_t a = 0; a < scene.animations.size(); ++a) {
      const Animation& animation = scene.animations[a];
      for (bool last : {false, true}) {
        SCOPED_TRACE(f.path + " " + animation.name + (last ? " last" : " first"));
        const int frame = last ? animation.frame_count() - 1 : 0;
        const std::vector<glm::vec3> ours = posed_corners(scene, &animation, frame);
        const std::vector<glm::vec3> theirs = assimp_skinned(file, int(a), last, f.frame);
        EXPECT_LT(farthest_nearest(ours, theirs), 1e-4);
        EXPECT_LT(farthest_nearest(theirs, ours), 1e-4);
      }
    }
  }
}

} // namespace
} // namespace gb::test

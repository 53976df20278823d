// Every corpus OBJ and FBX either loads into a valid scene or fails with a gb::Error naming
// the file, and which of the two is decided per file (below, with the reason). Hand-checked
// counts on a few files.
#include "core/error.h"
#include "importers/assimp/assimp_reader.h"
#include "tests/assimp_import/assimp_import_support.h"
#include "tests/support/test_support.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <thread>

#include <gtest/gtest.h>

namespace gb::test {
namespace {

namespace fs = std::filesystem;

struct Expected {
  size_t triangles = 0; // 0 = must fail
  std::string error;    // part of the message when it fails
};

// Triangles counted by hand from the files (faces fanned: an n-gon gives n - 2).
const std::map<std::string, Expected>& expected_outcomes() {
  static const std::map<std::string, Expected> table = {
      {"obj/box/box.obj", {12, ""}},                 // 6 quads
      {"obj/box_UTF16BE/box_UTF16BE.obj", {12, ""}}, // the same box once decoded from UTF-16
      {"obj/box_without_lineending/box_without_lineending.obj", {12, ""}},
      {"obj/concave_polygon/concave_polygon.obj", {64, ""}}, // one 66-gon
      // mtllib names a missing .mat; Assimp falls back to the .mtl of the same stem
      {"obj/cube_mtllib_after_g/cube_mtllib_after_g.obj", {12, ""}},
      {"obj/cube_usemtl/cube_usemtl.obj", {12, ""}}, // usemtl mtl3 is undefined: a default
      {"obj/spider/spider.obj", {1368, ""}},
      {"obj/testmixed/testmixed.obj", {12, ""}}, // plus 6 lines and 6 points, skipped
      {"fbx/blender_279_sausage_7400_binary.fbx", {576, ""}},
      {"fbx/blender_331_static_blend_shape_7400_binary.fbx", {12, ""}},
      {"fbx/box.fbx", {12, ""}},
      {"fbx/boxWithCompressedCTypeArray.FBX", {12, ""}},
      {"fbx/huesitos.fbx", {120, ""}},
      // FBX 5 (header version 3000): Assimp reads FBX 2011 and later only
      {"fbx/max7_skin_5000_binary.fbx", {0, "old format version"}},
      {"fbx/max_transformed_skin_7500_binary.fbx", {176, ""}},
      // a skeleton with an empty take and no geometry: nothing to make a model of
      {"fbx/maya_character_7500_binary.fbx", {0, "no meshes"}},
      {"fbx/maya_kenney_character_7700_binary.fbx", {1604, ""}},
      {"fbx/maya_transformed_skin_7700_ascii.fbx", {36, ""}},
  };
  return table;
}

std::vector<std::string> corpus_models(const fs::path& corpus) {
  std::vector<std::string> files;
  for (const char* folder : {"obj", "fbx"})
    for (const auto& entry : fs::recursive_directory_iterator(corpus / folder)) {
      std::string ext = entry.path().extension().string();
      for (char& c : ext) c = char(std::tolower(uint8_t(c)));
      if (ext == ".obj" || ext == ".fbx")
        files.push_back(fs::relative(entry.path(), corpus).generic_string());
    }
  std::sort(files.begin(), files.end());
  return files;
}

TEST(AssimpImportCorpus, EveryObjAndFbxLoadsOrFailsNamingTheFile) {
  GB_REQUIRE_CORPUS(corpus);
  const std::vector<std::string> files = corpus_models(corpus);
  EXPECT_EQ(files.size(), expected_outcomes().size());
  for (const std::string& relative : files) {
    SCOPED_TRACE(relative);
    const auto found = expected_outcomes().find(relative);
    ASSERT_NE(found, expected_outcomes().end()) << "new corpus file: decide its outcome";
    const fs::path file = corpus / relative;
    try {
      std::vector<std::string> warnings;
      const Scene scene = read_assimp(file, &warnings);
      EXPECT_EQ(triangle_count(scene), found->second.triangles);
      expect_valid_scene(scene, relative);
      for (const std::string& w : warnings) EXPECT_EQ(w.rfind(file.string() + ": ", 0), 0u) << w;
    } catch (const Error& e) {
      EXPECT_EQ(found->second.triangles, 0u) << e.what();
      EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(found->second.error), std::string::npos) << e.what();
    }
  }
}

TEST(AssimpImportCorpus, TestMixedSkipsPointsAndLinesWithOneWarning) {
  GB_REQUIRE_CORPUS(corpus);
  std::vector<std::string> warnings;
  const Scene scene = read_assimp(corpus / "obj/testmixed/testmixed.obj", &warnings);
  EXPECT_EQ(triangle_count(scene), 12u);
  EXPECT_TRUE(scene.warnings.empty()) << "warnings went to the given vector";
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("points and lines skipped"), std::string::npos) << warnings[0];
}

TEST(AssimpImportCorpus, BoxAndPolygonAreOneRigidMeshEach) {
  GB_REQUIRE_CORPUS(corpus);
  const Scene box = read_assimp(corpus / "obj/box/box.obj");
  ASSERT_EQ(box.materials.size(), 1u); // Assimp's unused DefaultMaterial is left out
  EXPECT_EQ(box.materials[0].name, "Default");
  EXPECT_EQ(box.materials[0].image, -1);
  ASSERT_EQ(box.bones.size(), 1u) << "the mesh node; Assimp's root (the file) is no bone";
  EXPECT_EQ(box.bones[0].name, "1");
  const Extents e = extents(corner_positions(box));
  EXPECT_NEAR(e.min.x, -0.5f, 1e-6f);
  EXPECT_NEAR(e.max.y, 0.5f, 1e-6f);
  const Scene polygon = read_assimp(corpus / "obj/concave_polygon/concave_polygon.obj");
  ASSERT_EQ(polygon.meshes.size(), 1u);
  EXPECT_EQ(polygon.meshes[0].triangles.size(), 64u);
  EXPECT_EQ(polygon.materials.at(0).name, "test");
  // The polygon lies in the plane x = -1.146 and its file normal is +X-ish: fanned
  // triangles keep facing the way the file's normal says.
  for (const Triangle& t : polygon.meshes[0].triangles) {
    const glm::vec3 n = glm::cross(t.corners[1].position - t.corners[0].position,
                                   t.corners[2].position - t.corners[0].position);
    if (glm::length(n) > 1e-9f) {
      EXPECT_GT(glm::dot(n, t.corners[0].normal), 0.0f);
    }
  }
}

std::vector<glm::vec2> obj_texture_coordinates(const fs::path& file) {
  std::ifstream in(file);
  std::vector<glm::vec2> uvs;
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    std::string tag;
    double u = 0, v = 0;
    if (fields >> tag && tag == "vt" && fields >> u >> v)
      uvs.push_back(glm::vec2(float(u), float(v)));
  }
  return uvs;
}

TEST(AssimpImportCorpus, SpiderHasFourTexturedMaterialsAndTheFilesUvs) {
  GB_REQUIRE_CORPUS(corpus);
  std::vector<std::string> warnings;
  const Scene scene = read_assimp(corpus / "obj/spider/spider.obj", &warnings);
  // Brusttex is defined in spider.mtl but no face uses it. Paths are written ".\name.jpg".
  const std::map<std::string, std::pair<int, int>> sizes = {{"Skin", {250, 250}},
                                                            {"HLeibTex", {249, 250}},
                                                            {"BeinTex", {768, 768}},
                                                            {"Augentex", {128, 128}}};
  ASSERT_EQ(scene.materials.size(), sizes.size());
  EXPECT_EQ(scene.images.size(), 4u);
  for (const Material& m : scene.materials) {
    SCOPED_TRACE(m.name);
    ASSERT_TRUE(sizes.count(m.name));
    ASSERT_GE(m.image, 0);
    EXPECT_EQ(scene.images[size_t(m.image)].width, sizes.at(m.name).first);
    EXPECT_EQ(scene.images[size_t(m.image)].height, sizes.at(m.name).second);
  }
  EXPECT_TRUE(warnings.empty()) << warnings.front();
  // uv as the file writes it (OBJ's vt has v up, the scene's convention): no flip.
  const auto file_uvs = obj_texture_coordinates(corpus / "obj/spider/spider.obj");
  ASSERT_EQ(file_uvs.size() > 200, true);
  size_t checked = 0;
  for (const Mesh& mesh : scene.meshes)
    for (const Triangle& t : mesh.triangles)
      for (const Vertex& v : t.corners) {
        ++checked;
        ASSERT_TRUE(
            std::any_of(file_uvs.begin(), file_uvs.end(),
                        [&](const glm::vec2& uv) { return glm::distance(uv, v.uv) < 1e-6f; }))
            << mesh.name << " uv " << v.uv.x << " " << v.uv.y;
      }
  EXPECT_EQ(checked, 1368u * 3);
}

TEST(AssimpImportCorpus, HuesitosHasTheNineSkinJointsAsBones) {
  GB_REQUIRE_CORPUS(corpus);
  const Scene scene = read_assimp(corpus / "fbx/huesitos.fbx");
  // Bone .. Bone.008 are the 9 clusters; the Armature node above them folds into "Bone", and
  // the leaf LimbNodes without clusters, the lamp and the camera are no bones.
  ASSERT_EQ(scene.bones.size(), 9u);
  EXPECT_EQ(scene.bones[0].name, "Bone");
  EXPECT_EQ(scene.bones[0].parent, -1);
  std::set<std::string> names;
  for (const Bone& b : scene.bones) names.insert(b.name);
  for (int i = 1; i <= 8; ++i) EXPECT_TRUE(names.count("Bone.00" + std::to_string(i))) << i;
  EXPECT_EQ(scene.bones[size_t(find_bone(scene, "Bone.001"))].parent, 0);
}

TEST(AssimpImportCorpus, AnimationCountsAndFramesAtTheRequestedRate) {
  GB_REQUIRE_CORPUS(corpus);
  const Scene sausage = read_assimp(corpus / "fbx/blender_279_sausage_7400_binary.fbx");
  // Three stacks at 24 ticks per second: Base keys 0..1, Spin and Wiggle 0..19.
  ASSERT_EQ(sausage.animations.size(), 3u);
  EXPECT_EQ(sausage.animations[0].name, "Skeleton|Base");
  EXPECT_EQ(sausage.animations[0].frame_count(), 2);  // round(1 / 24 * 30) + 1
  EXPECT_EQ(sausage.animations[1].frame_count(), 25); // round(19 / 24 * 30) + 1
  EXPECT_EQ(sausage.animations[2].name, "Skeleton|Wiggle");
  AssimpReadOptions options;
  options.fps = 24.0f;
  const Scene at24 =
      read_assimp(corpus / "fbx/blender_279_sausage_7400_binary.fbx", nullptr, options);
  EXPECT_EQ(at24.animations[1].frame_count(), 20); // one frame per key
  EXPECT_EQ(at24.animations[1].fps, 24.0f);
  // huesitos: 39 ticks at 25 per second.
  const Scene huesitos = read_assimp(corpus / "fbx/huesitos.fbx");
  ASSERT_EQ(huesitos.animations.size(), 1u);
  EXPECT_EQ(huesitos.animations[0].frame_count(), 48); // round(39 / 25 * 30) + 1
  EXPECT_EQ(std::count(huesitos.animations[0].bone_present.begin(),
                       huesitos.animations[0].bone_present.end(), 1),
            9);
}

TEST(AssimpImportCorpus, DroppedFeaturesWarnOnce) {
  GB_REQUIRE_CORPUS(corpus);
  std::vector<std::string> warnings;
  read_assimp(corpus / "fbx/blender_331_static_blend_shape_7400_binary.fbx", &warnings);
  EXPECT_EQ(std::count_if(warnings.begin(), warnings.end(),
                          [](const std::string& w) {
                            return w.find("blend shapes dropped") != std::string::npos;
                          }),
            1);
  // maya_transformed_skin animates only the skinned mesh's own node, which skinning ignores.
  warnings.clear();
  const Scene scene = read_assimp(corpus / "fbx/maya_transformed_skin_7700_ascii.fbx", &warnings);
  EXPECT_TRUE(scene.animations.empty());
  EXPECT_TRUE(std::any_of(warnings.begin(), warnings.end(), [](const std::string& w) {
    return w.find("channel of node 'pCube1' moves no bone") != std::string::npos;
  }));
}

// Readers share no state: loads on several threads at once (the first ones also racing to
// load the image decoder module) equal a load on its own.
TEST(AssimpImportCorpus, ConcurrentLoadsEqualASerialOne) {
  GB_REQUIRE_CORPUS(corpus);
  const fs::path spider = corpus / "obj/spider/spider.obj";
  const fs::path huesitos = corpus / "fbx/huesitos.fbx";
  std::vector<Scene> scenes(4);
  std::vector<std::thread> threads;
  for (size_t i = 0; i < scenes.size(); ++i)
    threads.emplace_back([&, i] { scenes[i] = read_assimp(i % 2 ? huesitos : spider); });
  for (std::thread& t : threads) t.join();
  const Scene serial_spider = read_assimp(spider), serial_huesitos = read_assimp(huesitos);
  for (size_t i = 0; i < scenes.size(); ++i)
    EXPECT_TRUE(scenes[i] == (i % 2 ? serial_huesitos : serial_spider)) << i;
}

} // namespace
} // namespace gb::test

// parse_assimp from memory: a small OBJ, no external files looked up, and damaged or garbage
// bytes end in a clean gb::Error naming the given name.
#include "core/error.h"
#include "core/files.h"
#include "importers/assimp/assimp_reader.h"
#include "tests/assimp_import/assimp_import_support.h"
#include "tests/support/test_support.h"

#include <random>

#include <glm/geometric.hpp>

#include <gtest/gtest.h>

namespace gb::test {
namespace {

std::span<const uint8_t> bytes_of(const std::string& text) {
  return {reinterpret_cast<const uint8_t*>(text.data()), text.size()};
}

const std::string kQuad = "mtllib quad.mtl\n"
                          "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
                          "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n"
                          "usemtl stone\n"
                          "f 1/1 2/2 3/3 4/4\n";

TEST(AssimpImportMemory, SmallObjFromMemory) {
  std::vector<std::string> warnings;
  const Scene scene = parse_assimp(bytes_of(kQuad), "quad.obj", &warnings);
  expect_valid_scene(scene, "quad");
  ASSERT_EQ(triangle_count(scene), 2u);
  // Counter-clockwise seen from +Z, as the file's face is; uv as written (v up).
  for (const Triangle& t : scene.meshes[0].triangles) {
    const glm::vec3 n = glm::cross(t.corners[1].position - t.corners[0].position,
                                   t.corners[2].position - t.corners[0].position);
    EXPECT_GT(n.z, 0.0f);
    for (const Vertex& v : t.corners) {
      EXPECT_FLOAT_EQ(v.uv.x, v.position.x);
      EXPECT_FLOAT_EQ(v.uv.y, v.position.y);
      EXPECT_NEAR(v.normal.z, 1.0f, 1e-5f) << "smooth normals generated where missing";
    }
  }
  ASSERT_EQ(scene.materials.size(), 1u);
  EXPECT_EQ(scene.materials[0].name, "stone");
}

TEST(AssimpImportMemory, ExternalFilesAreNotLookedUp) {
  // quad.mtl exists beside the test's working copy of the OBJ, but memory reads never open it.
  const auto dir = scratch_dir("assimp_memory_mtl");
  write_file_atomic(dir / "quad.mtl", "newmtl stone\nKd 1 0 0\nmap_Kd stone.png\n");
  write_file_atomic(dir / "quad.obj", kQuad);
  const Scene from_memory = parse_assimp(bytes_of(kQuad), (dir / "quad.obj").string());
  EXPECT_NE(from_memory.materials.at(0).base_color, glm::vec4(1, 0, 0, 1)) << "no .mtl read";
  std::vector<std::string> warnings;
  const Scene from_file = read_assimp(dir / "quad.obj", &warnings);
  EXPECT_EQ(from_file.materials.at(0).base_color, glm::vec4(1, 0, 0, 1)) << "the .mtl read";
  EXPECT_EQ(from_file.materials[0].image, -1);
  ASSERT_FALSE(warnings.empty());
  EXPECT_NE(warnings[0].find("stone.png"), std::string::npos) << warnings[0];
}

TEST(AssimpImportMemory, MaterialNamesAreUniqueIgnoringCase) {
  // Materials are matched ignoring case downstream (find_material): "stone" after "Stone" is
  // renamed.
  const std::string obj = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\n"
                          "usemtl Stone\nf 1 2 3\nusemtl stone\nf 2 4 3\n";
  const Scene scene = parse_assimp(bytes_of(obj), "names.obj");
  ASSERT_EQ(scene.materials.size(), 2u);
  EXPECT_EQ(scene.materials[0].name, "Stone");
  EXPECT_EQ(scene.materials[1].name, "stone_2");
  EXPECT_NE(scene.meshes[0].triangles[0].material, scene.meshes[0].triangles[1].material);
}

void expect_clean_error(const std::string& bytes, const std::string& name) {
  try {
    parse_assimp(bytes_of(bytes), name);
    ADD_FAILURE() << name << " loaded";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
  }
}

TEST(AssimpImportMemory, GarbageGivesACleanError) {
  std::mt19937 random(5);
  std::string noise(4096, '\0');
  for (char& c : noise) c = char(random());
  for (const char* name : {"noise.obj", "noise.fbx", "noise.dae", "noise.xyz"})
    expect_clean_error(noise, name);
  expect_clean_error("", "empty.obj");
  expect_clean_error("Kaydara FBX Binary  \0\x1a\0", "header_only.fbx");
  expect_clean_error("# only a comment\n", "comment.obj");
  expect_clean_error("v 0 0 0\nl 1 1\n", "lines_only.obj");
}

TEST(AssimpImportMemory, TruncatedCorpusFbxGivesACleanError) {
  GB_REQUIRE_CORPUS(corpus);
  const std::string whole = read_file(corpus / "fbx/huesitos.fbx");
  for (size_t keep : {size_t(27), whole.size() / 3, whole.size() / 2, whole.size() - 100}) {
    SCOPED_TRACE(keep);
    try {
      const Scene scene = parse_assimp(bytes_of(whole.substr(0, keep)), "cut.fbx");
      expect_valid_scene(scene, "cut.fbx"); // what survives must still be a valid scene
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("cut.fbx"), std::string::npos) << e.what();
    }
  }
}

} // namespace
} // namespace gb::test

// Axes and units: FBX's global settings are honoured (Assimp 5.2.5 applies neither), so that
// Z-up and Y-up, centimetre and metre files all come out Y up in metres, front +Z.
#include "core/files.h"
#include "core/math.h"
#include "importers/assimp/assimp_reader.h"
#include "tests/assimp_import/assimp_import_support.h"
#include "tests/support/test_support.h"

#include <gtest/gtest.h>

namespace gb::test {
namespace {

namespace fs = std::filesystem;

void expect_near(const glm::vec3& a, const glm::vec3& b, float tolerance, const std::string& what) {
  EXPECT_NEAR(a.x, b.x, tolerance) << what;
  EXPECT_NEAR(a.y, b.y, tolerance) << what;
  EXPECT_NEAR(a.z, b.z, tolerance) << what;
}

glm::vec3 bone_world_position(const Scene& scene, const std::string& name) {
  const int b = find_bone(scene, name);
  EXPECT_GE(b, 0) << name;
  return b < 0 ? glm::vec3(0.0f) : glm::vec3(rest_world_matrices(scene.bones)[size_t(b)][3]);
}

TEST(AssimpImportFrame, BoxFbxInMetresMatchesBlendersImport) {
  GB_REQUIRE_CORPUS(corpus);
  // UnitScaleFactor 100 (1 unit = 1 m), Y up. Blender 3.4's FBX importer puts the box at
  // x -0.226..0.284, y -0.465..0.065, z -0.162..0.244 (Z up, -Y front), i.e. in glTF axes
  // (x, z, -y) as below.
  const Extents e = extents(corner_positions(read_assimp(corpus / "fbx/box.fbx")));
  expect_near(e.min, {-0.226f, -0.162f, -0.065f}, 1e-3f, "min");
  expect_near(e.max, {0.284f, 0.244f, 0.465f}, 1e-3f, "max");
}

TEST(AssimpImportFrame, CentimetreFilesComeOutInMetres) {
  GB_REQUIRE_CORPUS(corpus);
  // huesitos: UnitScaleFactor 1 (cm), the Armature and Cylinder nodes scaled 100 by Blender;
  // Blender's importer measures z 0.003..5.442 (its up), so Y here.
  const Extents h = extents(corner_positions(read_assimp(corpus / "fbx/huesitos.fbx")));
  expect_near(h.min, {-1.058f, 0.003f, -5.289f}, 1e-3f, "huesitos min");
  expect_near(h.max, {4.299f, 5.442f, -2.073f}, 1e-3f, "huesitos max");
  // boxWithCompressedCTypeArray: a unit cube in centimetres.
  const Extents c =
      extents(corner_positions(read_assimp(corpus / "fbx/boxWithCompressedCTypeArray.FBX")));
  expect_near(c.size(), glm::vec3(0.01f), 1e-6f, "cube");
}

TEST(AssimpImportFrame, MaxZUpFileComesOutYUp) {
  GB_REQUIRE_CORPUS(corpus);
  // 3ds Max: UpAxis Z, FrontAxis -Y, centimetres. Bone001's translation in the file (a root
  // node) is (-25.4, -19.3, 1.51): here (x, z, -y) / 100.
  const Scene scene = read_assimp(corpus / "fbx/max_transformed_skin_7500_binary.fbx");
  expect_near(bone_world_position(scene, "Bone001"), {-0.2540f, 0.0151f, 0.1930f}, 1e-3f,
              "Bone001");
  // The tail's bind mesh stands on the ground plane: file z 0..61.6 cm under its node.
  const Extents e = extents(corner_positions(scene));
  EXPECT_GT(e.size().y, 0.5f);
  EXPECT_LT(e.size().z, 0.25f);
}

TEST(AssimpImportFrame, MayaCharacterStandsAlongY) {
  GB_REQUIRE_CORPUS(corpus);
  const Scene scene = read_assimp(corpus / "fbx/maya_kenney_character_7700_binary.fbx");
  const Extents e = extents(corner_positions(scene));
  EXPECT_NEAR(e.min.y, 0.0f, 0.01f) << "feet on the ground";
  EXPECT_GT(e.size().y, e.size().z * 3.0f);
  const float head = bone_world_position(scene, "Head").y;
  const float hips = bone_world_position(scene, "Hips").y;
  const float foot = bone_world_position(scene, "LeftFoot").y;
  EXPECT_GT(head, hips);
  EXPECT_GT(hips, foot);
}

TEST(AssimpImportFrame, BlenderCharacterFacesPlusZ) {
  // fixtures/blender/character.fbx: Y up, cm with Blender's 100x root scale, 1.80 m tall, the
  // nose and toes towards the front (+Z in glTF: z -0.12 .. 0.17).
  const fs::path file = source_dir() / "fixtures/blender/character.fbx";
  if (!fs::exists(file)) GTEST_SKIP() << file << " not made yet";
  const Extents e = extents(corner_positions(read_assimp(file)));
  expect_near(e.min, {-0.468f, 0.0f, -0.12f}, 2e-3f, "min");
  expect_near(e.max, {0.468f, 1.8f, 0.17f}, 2e-3f, "max");
}

std::string replace_setting(std::string text, const std::string& name, const std::string& value) {
  const std::string key = "P: \"" + name + "\",";
  const size_t at = text.find(key);
  EXPECT_NE(at, std::string::npos) << name;
  if (at == std::string::npos) return text;
  const size_t comma = text.rfind(',', text.find('\n', at));
  return text.replace(comma + 1, text.find('\n', at) - comma - 1, value);
}

Scene parse_text(const std::string& text, std::vector<std::string>* warnings = nullptr) {
  return parse_assimp(std::span(reinterpret_cast<const uint8_t*>(text.data()), text.size()),
                      "maya_transformed_skin.fbx", warnings);
}

// The same ASCII FBX with only its GlobalSettings changed: the scene moves as they say.
TEST(AssimpImportFrame, GlobalSettingsMapTheFileIntoTheScene) {
  GB_REQUIRE_CORPUS(corpus);
  const std::string maya = read_file(corpus / "fbx/maya_transformed_skin_7700_ascii.fbx");
  const std::vector<glm::vec3> original = corner_positions(parse_text(maya));
  std::string max = replace_setting(maya, "UpAxis", "2");
  max = replace_setting(max, "FrontAxis", "1");
  max = replace_setting(max, "FrontAxisSign", "-1");
  max = replace_setting(max, "UnitScaleFactor", "2.54"); // inches
  const std::vector<glm::vec3> turned = corner_positions(parse_text(max));
  ASSERT_EQ(turned.size(), original.size());
  for (size_t i = 0; i < turned.size(); ++i) {
    const glm::vec3 p = original[i] * 2.54f;
    expect_near(turned[i], {p.x, p.z, -p.y}, 1e-5f, "corner " + std::to_string(i));
  }
  // Left-handed (CoordAxis -X): mirrored, windings turned so that faces still face out.
  std::vector<std::string> warnings;
  const Scene mirrored = parse_text(replace_setting(maya, "CoordAxisSign", "-1"), &warnings);
  EXPECT_FALSE(warnings.empty());
  const Scene plain = parse_text(maya);
  ASSERT_EQ(mirrored.meshes.at(0).triangles.size(), plain.meshes.at(0).triangles.size());
  for (size_t t = 0; t < plain.meshes[0].triangles.size(); ++t) {
    const auto& a = plain.meshes[0].triangles[t].corners;
    const auto& b = mirrored.meshes[0].triangles[t].corners;
    expect_near(b[0].position, {-a[0].position.x, a[0].position.y, a[0].position.z}, 1e-6f, "0");
    expect_near(b[1].position, {-a[2].position.x, a[2].position.y, a[2].position.z}, 1e-6f, "1");
    expect_near(b[1].normal, {-a[2].normal.x, a[2].normal.y, a[2].normal.z}, 1e-5f, "n");
  }
}

TEST(AssimpImportFrame, ObjIsTakenAsYUpMetres) {
  GB_REQUIRE_CORPUS(corpus);
  const Extents e =
      extents(corner_positions(read_assimp(corpus / "obj/cube_usemtl/cube_usemtl.obj")));
  expect_near(e.min, glm::vec3(0.0f), 1e-6f, "min");
  expect_near(e.max, glm::vec3(1.0f), 1e-6f, "max");
}

} // namespace
} // namespace gb::test

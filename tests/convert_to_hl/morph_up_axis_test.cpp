// Morph targets and the up axis (issue #17 §2) on Blender-made fixtures and the corpus: the
// default weights shape the base mesh and each drop is said in one line; --up z reads a file
// exported with "+Y Up" unticked, and such a file gets a one-line suggestion without it.
#include "core/coordinates.h"
#include "importers/gltf/gltf_reader.h"
#include "tests/support/test_support.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace gb::test {
namespace {

namespace fs = std::filesystem;

fs::path fixture(const std::string& name) {
  return source_dir() / "fixtures" / "blender" / name;
}

size_t lines_with(const std::vector<std::string>& lines, const std::string& text) {
  return size_t(std::count_if(lines.begin(), lines.end(), [&](const std::string& line) {
    return line.find(text) != std::string::npos;
  }));
}

glm::vec3 highest_corner(const Scene& scene) {
  glm::vec3 high(-1e9f);
  for (const Mesh& mesh : scene.meshes)
    for (const Triangle& t : mesh.triangles)
      for (const Vertex& v : t.corners) high = glm::max(high, v.position);
  return high;
}

TEST(MorphTargets, DefaultWeightsShapeTheBaseMesh) {
  std::vector<std::string> warnings;
  const Scene scene = read_gltf(fixture("morph_box.glb"), &warnings);
  for (const std::string& w : warnings) std::printf("%s\n", w.c_str());
  // The box is 0.4 m tall; "bulge" lifts its top by 0.8 m and stands at 0.5 (glTF Y is up).
  EXPECT_NEAR(highest_corner(scene).y, 0.4f + 0.5f * 0.8f, 1e-5f);
  EXPECT_NEAR(highest_corner(scene).x, 0.2f, 1e-5f) << "\"lean\" is at weight 0";
  EXPECT_EQ(lines_with(warnings, "2 morph targets dropped"), 1u);
  EXPECT_EQ(lines_with(warnings, "default weights (0.500000, 0.000000) applied"), 1u);
  // The shape-key action drives only weights: dropped, in one line naming it.
  EXPECT_TRUE(scene.animations.empty());
  EXPECT_EQ(lines_with(warnings, "(breathe) drives only morph weights; dropped"), 1u);
}

TEST(MorphTargets, CorpusAnimatedMorphCubeKeepsItsBaseShape) {
  GB_REQUIRE_CORPUS(corpus);
  std::vector<std::string> warnings;
  const Scene scene = read_gltf(
      corpus / "gltf" / "AnimatedMorphCube" / "glTF" / "AnimatedMorphCube.gltf", &warnings);
  EXPECT_FALSE(scene.meshes.empty());
  EXPECT_EQ(lines_with(warnings, "all default weights are 0, so the base shape is kept"), 1u);
  EXPECT_EQ(lines_with(warnings, "drives only morph weights; dropped"), 1u);
}

// The corners of a scene converted to Half-Life units, sorted.
std::vector<std::array<float, 3>> corners_in_half_life(Scene scene) {
  convert_coordinates(scene, CoordinateSystem{UpAxis::Z, 0.0254});
  std::vector<std::array<float, 3>> out;
  for (const Mesh& mesh : scene.meshes)
    for (const Triangle& t : mesh.triangles)
      for (const Vertex& v : t.corners) out.push_back({v.position.x, v.position.y, v.position.z});
  std::sort(out.begin(), out.end());
  return out;
}

TEST(UpAxis, ZUpExportReadWithUpZIsTheYUpExport) {
  std::vector<std::string> y_warnings, z_warnings, fixed_warnings;
  const Scene y_up = read_gltf(fixture("kit_tree.glb"), &y_warnings);
  const Scene z_up = read_gltf(fixture("kit_tree_zup.glb"), &z_warnings);
  GltfReadOptions up_z;
  up_z.up = UpAxis::Z;
  const Scene fixed = read_gltf(fixture("kit_tree_zup.glb"), &fixed_warnings, up_z);
  EXPECT_EQ(lines_with(y_warnings, "--up z"), 0u) << "a Y-up export needs no hint";
  EXPECT_EQ(lines_with(z_warnings, "--up z"), 1u) << "one line suggests the option";
  EXPECT_EQ(lines_with(fixed_warnings, "--up z"), 0u);
  const auto want = corners_in_half_life(y_up), got = corners_in_half_life(fixed);
  ASSERT_EQ(got.size(), want.size());
  for (size_t i = 0; i < want.size(); ++i)
    for (size_t c = 0; c < 3; ++c) ASSERT_NEAR(got[i][c], want[i][c], 1e-3f) << i;
  // Read as glTF says, the Z-up file lies on its back: its height is along the engine's Y.
  const auto lying = corners_in_half_life(z_up);
  float low = 1e9f, high = -1e9f;
  for (const auto& p : lying) low = std::min(low, p[1]), high = std::max(high, p[1]);
  EXPECT_GT(high - low, 40.0f); // the tree is 1.14 m = 44.9 units tall
}

TEST(UpAxis, ConvertSuggestsAndHonoursTheOption) {
  const fs::path out = scratch_dir("up_axis_cli");
  const std::string input = quoted(fixture("kit_tree_zup.glb").string());
  const RunResult plain = run_cli("convert " + input + " " + quoted((out / "a.mdl").string()));
  ASSERT_EQ(plain.exit_code, 0) << plain.output;
  EXPECT_NE(plain.output.find("convert with --up z"), std::string::npos) << plain.output;
  const RunResult fixed =
      run_cli("convert " + input + " " + quoted((out / "b.mdl").string()) + " --up z");
  ASSERT_EQ(fixed.exit_code, 0) << fixed.output;
  EXPECT_EQ(fixed.output.find("--up z"), std::string::npos) << fixed.output;
  EXPECT_NE(fixed.output.find("palette texture of 5 colours"), std::string::npos) << fixed.output;
  EXPECT_EQ(
      run_cli("convert " + input + " " + quoted((out / "c.mdl").string()) + " --up x").exit_code,
      2);
}

} // namespace
} // namespace gb::test

namespace gb::test {
namespace {

TEST(UpAxis, YUpBlenderFixturesGetNoSuggestion) {
  // The turret is longer along Z (its gun) than tall, but stands on Y = 0 as a Y-up model.
  for (const char* name : {"character.glb", "prop.glb", "turret.glb", "morph_box.glb"}) {
    std::vector<std::string> warnings;
    read_gltf(fixture(name), &warnings);
    EXPECT_EQ(lines_with(warnings, "--up z"), 0u) << name;
  }
}

} // namespace
} // namespace gb::test

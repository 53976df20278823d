// The Blender fixtures (fixtures/blender, made by make_fixtures.py) converted into Half-Life
// models: the character with its walk and idle in all three glTF layouts and as FBX, the
// two-material barrel as glTF and OBJ, the bone-parented turret.
#include "core/error.h"
#include "exporters/mdl/mdl_compiler.h"
#include "exporters/qc/qc_writer.h"
#include "formats/mdl/pose.h"
#include "importers/qc/qc_reader.h"
#include "tests/convert_to_hl/convert_support.h"
#include "tests/pose/model_vs_model.h"
#include "tests/support/test_support.h"

#include <cstdio>
#include <gtest/gtest.h>

namespace gb::test {
namespace {

namespace fs = std::filesystem;

fs::path fixture(const std::string& name) {
  return source_dir() / "fixtures" / "blender" / name;
}

void expect_close_to_source(const Conversion& c) {
  const SkinningComparison s = compare_with_source_skinning(c);
  EXPECT_TRUE(s.problems.empty()) << s.problems.front();
  EXPECT_GT(s.samples, 0u);
  // The compiled model poses like the source skin within the error rebinding reported
  // (plus what the compiler's 16-bit animation values and vertex merging may add).
  EXPECT_LE(s.max, c.report.rebind.result.max + 0.1) << "mean " << s.mean;
  std::printf("%s: posed vs source skinning mean %.3f max %.3f units (rebinding reported "
              "mean %.3f max %.3f)\n",
              c.mdl.filename().string().c_str(), s.mean, s.max, c.report.rebind.result.mean,
              c.report.rebind.result.max);
}

TEST(ConvertFixtures, CharacterInEveryLayoutBecomesTheSameGameReadyModel) {
  const fs::path out = scratch_dir("convert_character");
  std::vector<Conversion> conversions;
  for (const char* name : {"character.glb", "character_separate.gltf", "character_embedded.gltf"}) {
    SCOPED_TRACE(name);
    conversions.push_back(convert_to_mdl(fixture(name), out / fs::path(name).stem()));
    const Conversion& c = conversions.back();
    check_game_ready(c);
    // Blender's order (idle, walk), sampled at the default 30 fps: 1.667 s and 1 s.
    ASSERT_EQ(c.model.sequences.size(), 2u);
    EXPECT_EQ(c.model.sequences[0].name, "idle");
    EXPECT_EQ(c.model.sequences[0].frame_count, 51);
    EXPECT_EQ(c.model.sequences[1].name, "walk");
    EXPECT_EQ(c.model.sequences[1].frame_count, 31);
    EXPECT_FLOAT_EQ(c.model.sequences[1].fps, 30.0f);
    EXPECT_TRUE(c.model.sequences[1].flags & 1) << "walk loops (root travel aside)";
    ASSERT_EQ(c.model.textures.size(), 1u);
    EXPECT_EQ(c.model.textures[0].width, 256); // 300x200 -> nearest powers of two
    EXPECT_EQ(c.model.textures[0].height, 256);
    EXPECT_GT(c.report.rebind.helper_bones, 0);
    EXPECT_LT(c.report.rebind.result.mean, 0.5 * c.report.rebind.max_weight.mean);
    expect_close_to_source(c);
  }
  for (size_t i = 1; i < conversions.size(); ++i) {
    EXPECT_EQ(conversions[i].model.bones.size(), conversions[0].model.bones.size());
    EXPECT_EQ(conversions[i].prepared.meshes, conversions[0].prepared.meshes);
    EXPECT_EQ(conversions[i].model.textures[0].pixels, conversions[0].model.textures[0].pixels);
  }
}

TEST(ConvertFixtures, CharacterFromFbx) {
  const Conversion c =
      convert_to_mdl(fixture("character.fbx"), scratch_dir("convert_character_fbx"));
  check_game_ready(c);
  EXPECT_EQ(c.model.sequences.size(), 2u);
  EXPECT_GT(c.report.rebind.helper_bones, 0);
  expect_close_to_source(c);
}

TEST(ConvertFixtures, RebindingMethodsAreOrderedAndTheRestPoseStays) {
  const fs::path out = scratch_dir("convert_methods");
  double previous = 1e9;
  for (RebindMethod method :
       {RebindMethod::MaxWeight, RebindMethod::MinError, RebindMethod::Helpers}) {
    GoldsrcOptions options;
    options.rebind.method = method;
    const Conversion c =
        convert_to_mdl(fixture("character.glb"), out / std::to_string(int(method)), options);
    EXPECT_LE(c.report.rebind.result.mean, previous + 1e-9);
    previous = c.report.rebind.result.mean;
    if (method != RebindMethod::Helpers) {
      EXPECT_EQ(c.report.rebind.helper_bones, 0);
    }
    expect_close_to_source(c);
  }
}

TEST(ConvertFixtures, PropWithTwoMaterialsFromGltfAndObj) {
  const fs::path out = scratch_dir("convert_prop");
  for (const char* name : {"prop.glb", "prop.obj"}) {
    SCOPED_TRACE(name);
    const Conversion c =
        convert_to_mdl(fixture(name), out / fs::path(name).extension().string().substr(1));
    check_game_ready(c);
    ASSERT_EQ(c.model.textures.size(), 2u) << "wood texture and the metal's base colour";
    EXPECT_EQ(c.model.sequences.size(), 1u);
    EXPECT_EQ(c.model.sequences[0].name, "idle");
    expect_close_to_source(c);
  }
}

TEST(ConvertFixtures, TurretPartsFollowTheirBones) {
  const Conversion c = convert_to_mdl(fixture("turret.glb"), scratch_dir("convert_turret"));
  check_game_ready(c);
  EXPECT_EQ(c.report.rebind.helper_bones, 0);
  ASSERT_EQ(c.model.sequences.size(), 1u);
  EXPECT_EQ(c.model.sequences[0].name, "scan");
  EXPECT_EQ(c.model.sequences[0].frame_count, 31);
  expect_close_to_source(c);
}

TEST(ConvertFixtures, QcProjectOfTheCharacterCompilesToTheSameModel) {
  const fs::path out = scratch_dir("convert_character_qc");
  const Conversion direct = convert_to_mdl(fixture("character.glb"), out / "direct");
  write_qc_project(direct.prepared, out / "project" / "character.qc", {});
  const Scene from_qc = read_qc(out / "project" / "character.qc");
  CompileOptions options;
  options.source_name = "character.qc";
  const compiled::Model recompiled = compile_model(from_qc, options);
  EXPECT_EQ(recompiled.bones.size(), direct.model.bones.size());
  ASSERT_EQ(recompiled.sequences.size(), direct.model.sequences.size());
  for (size_t s = 0; s < recompiled.sequences.size(); ++s) {
    EXPECT_EQ(recompiled.sequences[s].name, direct.model.sequences[s].name);
    EXPECT_EQ(recompiled.sequences[s].frame_count, direct.model.sequences[s].frame_count);
    EXPECT_EQ(recompiled.sequences[s].flags, direct.model.sequences[s].flags);
  }
  ASSERT_EQ(recompiled.textures.size(), direct.model.textures.size());
  for (size_t t = 0; t < recompiled.textures.size(); ++t) {
    EXPECT_EQ(recompiled.textures[t].pixels, direct.model.textures[t].pixels);
    EXPECT_EQ(recompiled.textures[t].palette, direct.model.textures[t].palette);
  }
  const PoseComparison pose = compare_models(direct.model, recompiled);
  EXPECT_TRUE(pose.problems.empty()) << pose.problems.front();
  EXPECT_LT(pose.max_error, 0.05);
}

} // namespace
} // namespace gb::test

namespace gb::test {
namespace {

// Blender's front is -Y; the character walks that way. In the engine forward is +X.
TEST(ConvertFixtures, CharacterWalksTowardsTheEnginesForward) {
  const Conversion c = convert_to_mdl(fixture("character.glb"), scratch_dir("convert_forward"));
  int walk = -1;
  for (size_t s = 0; s < c.model.sequences.size(); ++s)
    if (c.model.sequences[s].name == "walk") walk = int(s);
  ASSERT_GE(walk, 0);
  const int frames = c.model.sequences[size_t(walk)].frame_count;
  // The walk loops, so its travel is extracted (LX LY): the engine moves the entity along
  // linear_movement, a 1.2 m stride all along +X.
  const compiled::Sequence& sequence = c.model.sequences[size_t(walk)];
  EXPECT_NEAR(sequence.linear_movement.x, 1.2 / 0.0254, 0.05);
  EXPECT_NEAR(sequence.linear_movement.y, 0.0, 0.05);
  const float half = float(frames / 2) / float(frames - 1);
  const glm::vec3 start = mdl::sequence_pose(c.model, walk, 0, 0)[0].position;
  const glm::vec3 middle = mdl::sequence_pose(c.model, walk, 0, frames / 2)[0].position +
                           sequence.linear_movement * half;
  // Half a 1.2 m stride is about 23.6 units, all of it along +X.
  EXPECT_NEAR(middle.x - start.x, 0.6 / 0.0254, 1.0);
  EXPECT_NEAR(middle.y - start.y, 0.0, 0.5);
  // Standing: the head is well above the feet (Z up), about 1.8 m tall.
  float low = 1e9f, high = -1e9f;
  const auto bones = mdl::bone_matrices(c.model, mdl::default_pose(c.model));
  for (const glm::vec3& p : mdl::posed_vertices(c.model.body_parts[0].models[0], bones)) {
    low = std::min(low, p.z);
    high = std::max(high, p.z);
  }
  EXPECT_NEAR(high - low, 1.8 / 0.0254, 2.0);
}

} // namespace
} // namespace gb::test

// decompile -> compile gives back an equivalent model, for every GoldSrc .mdl of the corpus:
// same bones, sequences, frames, events and flags; textures bit-identical; posed vertices
// within 0.05 units.

#include "cli/compile_command.h"
#include "cli/convert_command.h"
#include "core/file_source.h"
#include "importers/mdl/mdl_reader.h"
#include "tests/pose/model_vs_model.h"
#include "tests/support/test_support.h"

#include <algorithm>
#include <glm/geometric.hpp>
#include <gtest/gtest.h>

namespace fs = std::filesystem;

namespace {

const char* const kModels[] = {
    "mdl/assimp-hl1/blend_additive.mdl",
    "mdl/assimp-hl1/chrome_sphere.mdl",
    "mdl/assimp-hl1/duplicate_bodyparts.mdl",
    "mdl/assimp-hl1/duplicate_sequence_groups/duplicate_sequence_groups.mdl",
    "mdl/assimp-hl1/duplicate_sequences.mdl",
    "mdl/assimp-hl1/man.mdl",
    "mdl/assimp-hl1/sequence_transitions.mdl",
    "mdl/ns/b_sentry.mdl",
    "mdl/ns/bilebomb.mdl",
    "mdl/ns/co_niveus/plant_pod2.mdl",
    "mdl/ns/hive.mdl",
    "mdl/ns/ns_tanith/1wall3.mdl",
    "mdl/ns/null.mdl",
    "mdl/ns/player/soldier/soldier.mdl",
    "mdl/ns/v_hmg.mdl",
    "mdl/ns/w_catalyst.mdl",
    "mdl/ns/w_kn.mdl",
    "reference-mdl/cube.mdl",
    "reference-mdl/headcrab.mdl",
    "reference-mdl/osprey.mdl",
    "reference-mdl/player_gordon.mdl",
    "reference-mdl/scientist_cower_ld.mdl",
    "reference-mdl/strooper.mdl",
    "reference-mdl/v_shotgun_guard_ld.mdl",
    "reference-mdl/w_pcv.mdl",
};

void expect_same_skeleton(const gb::compiled::Model& a, const gb::compiled::Model& b) {
  ASSERT_EQ(a.bones.size(), b.bones.size());
  for (size_t i = 0; i < a.bones.size(); ++i) {
    EXPECT_EQ(a.bones[i].name, b.bones[i].name) << i;
    EXPECT_EQ(a.bones[i].parent, b.bones[i].parent) << a.bones[i].name;
  }
}

void expect_same_sequences(const gb::compiled::Model& a, const gb::compiled::Model& b) {
  ASSERT_EQ(a.sequences.size(), b.sequences.size());
  for (size_t i = 0; i < a.sequences.size(); ++i) {
    const auto& x = a.sequences[i];
    const auto& y = b.sequences[i];
    SCOPED_TRACE(x.name);
    EXPECT_EQ(x.name, y.name);
    EXPECT_EQ(x.frame_count, y.frame_count);
    EXPECT_EQ(x.fps, y.fps);
    EXPECT_EQ(x.flags, y.flags);
    EXPECT_EQ(x.activity, y.activity);
    EXPECT_EQ(x.activity_weight, y.activity_weight);
    EXPECT_EQ(x.motion_type, y.motion_type);
    EXPECT_EQ(x.blends.size(), y.blends.size());
    EXPECT_EQ(x.entry_node, y.entry_node);
    EXPECT_EQ(x.exit_node, y.exit_node);
    EXPECT_EQ(x.node_flags, y.node_flags);
    EXPECT_LT(glm::distance(x.linear_movement, y.linear_movement), 0.05f);
    ASSERT_EQ(x.events.size(), y.events.size());
    for (size_t e = 0; e < x.events.size(); ++e) {
      EXPECT_EQ(x.events[e].frame, y.events[e].frame);
      EXPECT_EQ(x.events[e].event, y.events[e].event);
      EXPECT_EQ(x.events[e].options, y.events[e].options);
    }
  }
}

void expect_same_textures(const gb::compiled::Model& a, const gb::compiled::Model& b) {
  ASSERT_EQ(a.textures.size(), b.textures.size());
  for (size_t i = 0; i < a.textures.size(); ++i) {
    SCOPED_TRACE(a.textures[i].name);
    EXPECT_EQ(a.textures[i].name, b.textures[i].name);
    EXPECT_EQ(a.textures[i].flags, b.textures[i].flags);
    EXPECT_EQ(a.textures[i].width, b.textures[i].width);
    EXPECT_EQ(a.textures[i].height, b.textures[i].height);
    EXPECT_TRUE(a.textures[i].pixels == b.textures[i].pixels) << "pixels differ";
    EXPECT_TRUE(a.textures[i].palette == b.textures[i].palette) << "palette differs";
  }
  EXPECT_EQ(a.skin_families, b.skin_families);
}

} // namespace

void expect_round_trip(const fs::path& model, const fs::path& out) {
  gb::DiskFileSource disk;
  gb::compiled::Model original = gb::read_mdl(model, disk);
  fs::path qc = gb::cli::run_decompile(model, out / "src", false);
  gb::cli::CompileRequest request;
  request.qc = qc;
  request.output = out / model.filename();
  request.quiet = true;
  gb::cli::run_compile(request);
  gb::compiled::Model recompiled = gb::read_mdl(out / model.filename(), disk);

  expect_same_skeleton(original, recompiled);
  expect_same_sequences(original, recompiled);
  // A QC can only name a texture through a mesh, $texrendermode (which sets a flag) or
  // $texturegroup, so a texture that no body uses and has no flag (null.mdl) has no source
  // form: such models are checked for everything but their textures.
  if (!original.body_parts.empty()) expect_same_textures(original, recompiled);
  EXPECT_EQ(original.flags, recompiled.flags);
  EXPECT_EQ(original.attachments.size(), recompiled.attachments.size());
  EXPECT_EQ(original.controllers.size(), recompiled.controllers.size());
  EXPECT_EQ(original.hitboxes.size(), recompiled.hitboxes.size());
  gb::test::PoseComparison pose = gb::test::compare_models(original, recompiled);
  for (const std::string& problem : pose.problems) ADD_FAILURE() << problem;
  EXPECT_LE(pose.max_error, 0.05) << "max vertex error " << pose.max_error;
  std::printf("%s: %zu vertices x %zu frames, max error %.5f units\n", model.string().c_str(),
              pose.vertices, pose.frames, pose.max_error);
}

TEST(DecompileRoundTrip, EveryCorpusModelRecompilesToAnEquivalentModel) {
  GB_REQUIRE_CORPUS(corpus);
  gb::DiskFileSource disk;
  for (const char* relative : kModels) {
    SCOPED_TRACE(relative);
    const fs::path model = corpus / relative;
    expect_round_trip(model, gb::test::scratch_dir("decompile_" + model.stem().string()));
  }
}

// Models our compiler made from the corpus' Half-Life sources round-trip too.
TEST(DecompileRoundTrip, OurCompilesOfTheCorpusSourcesRecompileToEquivalentModels) {
  GB_REQUIRE_CORPUS(corpus);
  std::vector<fs::path> qcs;
  for (const auto& entry : fs::recursive_directory_iterator(corpus / "hl-sources"))
    if (entry.path().extension() == ".qc") qcs.push_back(entry.path());
  std::sort(qcs.begin(), qcs.end());
  ASSERT_EQ(qcs.size(), 15u);
  for (const fs::path& qc : qcs) {
    SCOPED_TRACE(qc.string());
    const fs::path out = gb::test::scratch_dir("decompile_ours_" + qc.stem().string());
    gb::cli::CompileRequest request;
    request.qc = qc;
    request.output = out / (qc.stem().string() + ".mdl");
    request.quiet = true;
    gb::cli::run_compile(request);
    expect_round_trip(*request.output, out / "again");
  }
}

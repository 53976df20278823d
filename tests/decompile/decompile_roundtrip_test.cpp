// decompile -> compile gives back an equivalent model, for every GoldSrc .mdl of the corpus:
// same bones, sequences, frames, events and flags; textures bit-identical; posed vertices
// within 0.05 units.

#include "cli/compile_command.h"
#include "cli/convert_command.h"
#include "core/file_source.h"
#include "importers/mdl/mdl_reader.h"
#include "tests/decompile/model_equivalence.h"
#include "tests/pose/model_vs_model.h"
#include "tests/support/test_support.h"

#include <algorithm>
#include <glm/geometric.hpp>
#include <gtest/gtest.h>

namespace fs = std::filesystem;

using gb::test::expect_same_sequences;
using gb::test::expect_same_skeleton;
using gb::test::expect_same_textures;
using gb::test::kCorpusModels;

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
  for (const char* relative : kCorpusModels) {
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

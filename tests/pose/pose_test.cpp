// Poses every compiled corpus model (ours, and independent compiles of the same sources)
// and holds it against the pose computed straight from the SMD inputs.

#include "core/file_source.h"
#include "exporters/mdl/mdl_compiler.h"
#include "importers/mdl/mdl_reader.h"
#include "importers/qc/qc_reader.h"
#include "tests/pose/model_vs_model.h"
#include "tests/pose/model_vs_source.h"
#include "tests/support/test_support.h"

#include <gtest/gtest.h>

namespace fs = std::filesystem;

namespace {

constexpr double kTolerance = 0.05; // units, the bound

// Every QC of the corpus' Half-Life sources, relative to the corpus folder.
const char* const kSources[] = {
    "hl-sources/cube/models/cube/cube.qc",
    "hl-sources/headcrab/models/headcrab/headcrab.qc",
    "hl-sources/v_shotgun_guard_ld/models/v_shotgun/v_shotgun_guard_ld.qc",
    "hl-sources/strooper/models/strooper/strooper.qc",
    "hl-sources/player_gordon/models/player/player_gordon.qc",
    "hl-sources/osprey/models/osprey/osprey.qc",
    "hl-sources/scientist_cower_ld/models/scientist/scientist_cower_ld.qc",
    "hl-sources/w_pcv/models/w_pcv/w_pcv.qc",
    "hl-sources/assimp_man/models/man/man.qc",
    "hl-sources/assimp_chrome_sphere/models/chrome_sphere/chrome_sphere.qc",
    "hl-sources/assimp_blend_additive/models/blend_additive/blend_additive.qc",
    "hl-sources/assimp_duplicate_sequence_groups/models/duplicate_sequence_groups/"
    "duplicate_sequence_groups.qc",
    "hl-sources/assimp_sequence_transitions/models/sequence_transitions/sequence_transitions.qc",
    "hl-sources/assimp_duplicate_bodyparts/models/duplicate_bodyparts/duplicate_bodyparts.qc",
    "hl-sources/assimp_duplicate_sequences/models/duplicate_sequences/duplicate_sequences.qc",
};

// Independent compiles of the same sources: Valve's studiomdl (assimp's test models) and
// studiomdl++ (reference-mdl).
struct IndependentCompile {
  const char* mdl;
  const char* qc;
};
const IndependentCompile kIndependent[] = {
    {"mdl/assimp-hl1/man.mdl", "hl-sources/assimp_man/models/man/man.qc"},
    {"mdl/assimp-hl1/chrome_sphere.mdl",
     "hl-sources/assimp_chrome_sphere/models/chrome_sphere/chrome_sphere.qc"},
    {"mdl/assimp-hl1/blend_additive.mdl",
     "hl-sources/assimp_blend_additive/models/blend_additive/blend_additive.qc"},
    {"mdl/assimp-hl1/sequence_transitions.mdl",
     "hl-sources/assimp_sequence_transitions/models/sequence_transitions/sequence_transitions.qc"},
    {"mdl/assimp-hl1/duplicate_bodyparts.mdl",
     "hl-sources/assimp_duplicate_bodyparts/models/duplicate_bodyparts/duplicate_bodyparts.qc"},
    {"mdl/assimp-hl1/duplicate_sequences.mdl",
     "hl-sources/assimp_duplicate_sequences/models/duplicate_sequences/duplicate_sequences.qc"},
    {"reference-mdl/cube.mdl", "hl-sources/cube/models/cube/cube.qc"},
    {"reference-mdl/headcrab.mdl", "hl-sources/headcrab/models/headcrab/headcrab.qc"},
    {"reference-mdl/osprey.mdl", "hl-sources/osprey/models/osprey/osprey.qc"},
    {"reference-mdl/player_gordon.mdl", "hl-sources/player_gordon/models/player/player_gordon.qc"},
    {"reference-mdl/scientist_cower_ld.mdl",
     "hl-sources/scientist_cower_ld/models/scientist/scientist_cower_ld.qc"},
    {"reference-mdl/strooper.mdl", "hl-sources/strooper/models/strooper/strooper.qc"},
    {"reference-mdl/v_shotgun_guard_ld.mdl",
     "hl-sources/v_shotgun_guard_ld/models/v_shotgun/v_shotgun_guard_ld.qc"},
    {"reference-mdl/w_pcv.mdl", "hl-sources/w_pcv/models/w_pcv/w_pcv.qc"},
};

void expect_pose_matches(const gb::compiled::Model& model, const gb::Scene& scene,
                         const std::string& label) {
  gb::test::PoseComparison result = gb::test::compare_model_to_source(model, scene);
  for (const std::string& problem : result.problems) ADD_FAILURE() << label << ": " << problem;
  EXPECT_GT(result.vertices, 0u) << label;
  EXPECT_GT(result.frames, 0u) << label;
  EXPECT_LE(result.max_error, kTolerance) << label << ": max vertex error " << result.max_error;
  std::printf("%s: %zu vertices x %zu frames, max error %.5f units\n", label.c_str(),
              result.vertices, result.frames, result.max_error);
}

} // namespace

TEST(PoseAgainstSources, EveryCompiledCorpusModelPosesLikeItsSmdInputs) {
  GB_REQUIRE_CORPUS(corpus);
  const fs::path scratch = gb::test::scratch_dir("pose_compiled");
  gb::DiskFileSource disk;
  for (const char* qc : kSources) {
    SCOPED_TRACE(qc);
    gb::Scene scene = gb::read_qc(corpus / qc);
    gb::compiled::Model compiled = gb::compile_model(scene, {});
    const fs::path output = scratch / (fs::path(qc).stem().string() + ".mdl");
    gb::write_model_files(gb::serialize_model(compiled), output);
    gb::compiled::Model decoded = gb::read_mdl(output, disk);
    expect_pose_matches(decoded, scene, qc);
  }
}

TEST(PoseAgainstSources, IndependentCompilesPoseLikeTheSameSmdInputs) {
  GB_REQUIRE_CORPUS(corpus);
  gb::DiskFileSource disk;
  for (const IndependentCompile& pair : kIndependent) {
    SCOPED_TRACE(pair.mdl);
    gb::Scene scene = gb::read_qc(corpus / pair.qc);
    gb::compiled::Model model = gb::read_mdl(corpus / pair.mdl, disk);
    expect_pose_matches(model, scene, pair.mdl);
  }
}

// Our compile and studiomdl++'s of the same sources, posed frame by frame against each other.
TEST(PoseAgainstSources, OurCompilesPoseLikeStudiomdlPlusPlus) {
  GB_REQUIRE_CORPUS(corpus);
  const fs::path scratch = gb::test::scratch_dir("pose_vs_smdpp");
  gb::DiskFileSource disk;
  for (const IndependentCompile& pair : kIndependent) {
    if (std::string(pair.mdl).rfind("reference-mdl/", 0) != 0) continue;
    SCOPED_TRACE(pair.mdl);
    gb::Scene scene = gb::read_qc(corpus / pair.qc);
    const fs::path output = scratch / fs::path(pair.mdl).filename();
    gb::write_model_files(gb::serialize_model(gb::compile_model(scene, {})), output);
    gb::test::PoseComparison result =
        gb::test::compare_models(gb::read_mdl(corpus / pair.mdl, disk), gb::read_mdl(output, disk));
    for (const std::string& problem : result.problems) ADD_FAILURE() << problem;
    EXPECT_LE(result.max_error, kTolerance) << "max vertex error " << result.max_error;
    std::printf("ours vs %s: %zu vertices x %zu frames, max error %.5f units\n", pair.mdl,
                result.vertices, result.frames, result.max_error);
  }
}

// Our compile and Valve's own studiomdl's (reference-valve/) of every shared source, posed frame
// by frame against each other. Valve crops textures and drops unused bones; poses compare by
// bone name and vertex position, so neither matters here.
TEST(PoseAgainstSources, OurCompilesPoseLikeValveStudiomdl) {
  GB_REQUIRE_CORPUS(corpus);
  const fs::path scratch = gb::test::scratch_dir("pose_vs_valve");
  gb::DiskFileSource disk;
  for (const char* qc : kSources) {
    SCOPED_TRACE(qc);
    const std::string stem = fs::path(qc).stem().string();
    gb::Scene scene = gb::read_qc(corpus / qc);
    if (scene.game.model_name.size() > 63) scene.game.model_name = stem + ".mdl";
    const fs::path output = scratch / (stem + ".mdl");
    gb::write_model_files(gb::serialize_model(gb::compile_model(scene, {})), output);
    gb::test::PoseComparison result =
        gb::test::compare_models(gb::read_mdl(corpus / "reference-valve" / (stem + ".mdl"), disk),
                                 gb::read_mdl(output, disk));
    for (const std::string& problem : result.problems) ADD_FAILURE() << problem;
    EXPECT_GT(result.vertices, 0u);
    EXPECT_LE(result.max_error, kTolerance) << "max vertex error " << result.max_error;
    std::printf("ours vs reference-valve/%s.mdl: %zu vertices x %zu frames, max error %.5f units\n",
                stem.c_str(), result.vertices, result.frames, result.max_error);
  }
}

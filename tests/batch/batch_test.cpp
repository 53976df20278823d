// `goldbridge batch` as a user runs it: a mixed folder of corpus sources, compiled models with
// companions, glTF and broken files, converted to every target; the mirrored tree, the
// summary, the JSON report, exit codes, incremental re-runs and -j independence.

#include "tests/batch/batch_test_support.h"

#include <algorithm>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace fs = std::filesystem;
using namespace gb::test::batch;

namespace {

// The status of `input` in a report, "" when the report does not list it.
std::string status_of(const nlohmann::json& report, const std::string& input) {
  for (const auto& file : report["files"])
    if (file["input"] == input) return file["status"];
  return {};
}

std::string reason_of(const nlohmann::json& report, const std::string& input) {
  for (const auto& file : report["files"])
    if (file["input"] == input) return file["reason"];
  return {};
}

void expect_sorted_report(const nlohmann::json& report) {
  std::vector<std::string> inputs;
  for (const auto& file : report["files"]) inputs.push_back(file["input"]);
  EXPECT_TRUE(std::is_sorted(inputs.begin(), inputs.end()));
  EXPECT_EQ(report["totals"]["files"], inputs.size());
}

// Companions and sources that belong to a model must never be batch inputs.
void expect_no_companion_inputs(const nlohmann::json& report) {
  for (const char* part : {"models/manT.mdl", "models/man01.mdl", "models/w_knT.mdl",
                           "models/duplicate_sequence_groups/duplicate_sequence_groups01.mdl",
                           "dsg/shared_anims/triangle_idle.smd", "cube/models/cube/cube.smd",
                           "crate/crate_ref.smd", "crate/crate.bmp"})
    EXPECT_EQ(status_of(report, part), "") << part << " was taken as an input";
}

} // namespace

TEST(Batch, ToMdlMirrorsTheTreeAndListsFailures) {
  GB_REQUIRE_CORPUS(corpus);
  const fs::path dir = gb::test::scratch_dir("batch_to_mdl");
  const fs::path in = dir / "in";
  make_mixed_input(in, corpus, true);
  RunResult run = run_batch(in, dir / "out", "--to mdl -j2 --report " + quoted(dir / "r.json"));
  EXPECT_EQ(run.exit_code, 1) << run.output;
  for (const char* out :
       {"cube/models/cube/cube.mdl", "man/models/man/man.mdl",
        "dsg/models/duplicate_sequence_groups/duplicate_sequence_groups.mdl", "crate/crate.mdl"})
    EXPECT_TRUE(fs::is_regular_file(dir / "out" / out)) << out << "\n" << run.output;
  // The duplicate_sequence_groups sources declare 9 extra groups: companions beside the output.
  EXPECT_TRUE(fs::is_regular_file(
      dir / "out/dsg/models/duplicate_sequence_groups/duplicate_sequence_groups01.mdl"));

  nlohmann::json report = read_json(dir / "r.json");
  expect_sorted_report(report);
  expect_no_companion_inputs(report);
  EXPECT_EQ(status_of(report, "models/man.mdl"), "skipped");
  EXPECT_EQ(reason_of(report, "models/man.mdl"), "already a compiled model");
  EXPECT_EQ(status_of(report, "broken/truncated.mdl"), "skipped"); // .mdl --to mdl
  EXPECT_EQ(status_of(report, "broken/garbage.qc"), "failed");
  EXPECT_NE(reason_of(report, "broken/garbage.qc").find("garbage.qc:2:"), std::string::npos);
  EXPECT_EQ(status_of(report, "loose/bad.smd"), "failed");
  EXPECT_NE(reason_of(report, "loose/bad.smd").find("bad.smd:7:"), std::string::npos);
  EXPECT_EQ(report["totals"]["failed"], 2);
  // glTF, and OBJ through Assimp, become game-ready models too (issue #5).
  EXPECT_EQ(status_of(report, "gltf/BoxAnimated.glb"), "converted");
  EXPECT_EQ(status_of(report, "gltf/SimpleSkin.gltf"), "converted");
  EXPECT_EQ(status_of(report, "obj/box.obj"), "converted");
  EXPECT_TRUE(fs::is_regular_file(dir / "out/obj/box.mdl"));
  EXPECT_EQ(report["totals"]["converted"], 7);

  EXPECT_NE(run.output.find("failed 2"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("failed loose/bad.smd: "), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("ok crate/crate.mdl"), std::string::npos) << run.output;
  EXPECT_TRUE(temp_files(dir / "out").empty());
}

TEST(Batch, ToGlbConvertsCompiledModelsWithTheirCompanions) {
  GB_REQUIRE_CORPUS(corpus);
  const fs::path dir = gb::test::scratch_dir("batch_to_glb");
  make_mixed_input(dir / "in", corpus, true);
  RunResult run =
      run_batch(dir / "in", dir / "out", "--to glb -j2 --report " + quoted(dir / "r.json"));
  EXPECT_EQ(run.exit_code, 1) << run.output;
  for (const char* out : {"models/man.glb", "models/w_kn.glb", "models/chrome_sphere.glb",
                          "models/duplicate_sequence_groups/duplicate_sequence_groups.glb",
                          "crate/crate.glb", "cube/models/cube/cube.glb"})
    EXPECT_TRUE(is_complete_glb(dir / "out" / out)) << out << "\n" << run.output;
  EXPECT_FALSE(fs::exists(dir / "out/models/manT.glb"));
  EXPECT_FALSE(fs::exists(dir / "out/models/man01.glb"));
  nlohmann::json report = read_json(dir / "r.json");
  expect_no_companion_inputs(report);
  EXPECT_EQ(status_of(report, "gltf/BoxAnimated.glb"), "skipped");
  if (status_of(report, "gltf/SimpleSkin.gltf") == "converted") {
    EXPECT_TRUE(is_complete_glb(dir / "out/gltf/SimpleSkin.glb"));
  }
  EXPECT_EQ(status_of(report, "broken/truncated.mdl"), "failed");
  EXPECT_NE(reason_of(report, "broken/truncated.mdl").find("truncated.mdl: byte "),
            std::string::npos)
      << reason_of(report, "broken/truncated.mdl");
  EXPECT_EQ(status_of(report, "broken/garbage.qc"), "failed");
  EXPECT_EQ(report["totals"]["failed"], 3);
}

TEST(Batch, ToQcGivesEachModelItsOwnFolder) {
  GB_REQUIRE_CORPUS(corpus);
  const fs::path dir = gb::test::scratch_dir("batch_to_qc");
  make_mixed_input(dir / "in", corpus, true);
  RunResult run =
      run_batch(dir / "in", dir / "out", "--to qc -j2 --report " + quoted(dir / "r.json"));
  EXPECT_EQ(run.exit_code, 1) << run.output;
  EXPECT_TRUE(fs::is_regular_file(dir / "out/models/man/man.qc")) << run.output;
  EXPECT_TRUE(fs::is_regular_file(dir / "out/models/w_kn/w_kn.qc")) << run.output;
  EXPECT_TRUE(fs::is_regular_file(dir / "out/models/duplicate_sequence_groups/"
                                        "duplicate_sequence_groups/duplicate_sequence_groups.qc"));
  nlohmann::json report = read_json(dir / "r.json");
  EXPECT_EQ(status_of(report, "crate/crate.qc"), "skipped");
  EXPECT_EQ(reason_of(report, "crate/crate.qc"), "already a QC project");
  EXPECT_EQ(status_of(report, "broken/garbage.qc"), "skipped");
  EXPECT_EQ(status_of(report, "broken/truncated.mdl"), "failed");
  EXPECT_EQ(status_of(report, "loose/bad.smd"), "failed");
  // Each decompiled project compiles again.
  RunResult again = run_batch(dir / "out", dir / "again", "--to mdl -j2");
  EXPECT_EQ(again.exit_code, 0) << again.output;
  EXPECT_TRUE(fs::is_regular_file(dir / "again/models/man/man.mdl")) << again.output;
}

TEST(Batch, CleanFolderExitsZeroAndReRunsAreIncremental) {
  GB_REQUIRE_CORPUS(corpus);
  const fs::path dir = gb::test::scratch_dir("batch_incremental");
  make_mixed_input(dir / "in", corpus, false);
  RunResult first = run_batch(dir / "in", dir / "out", "--to mdl -j2");
  ASSERT_EQ(first.exit_code, 0) << first.output;
  const auto times = mtimes(dir / "out");
  ASSERT_FALSE(times.empty());

  RunResult second =
      run_batch(dir / "in", dir / "out", "--to mdl -j2 --report " + quoted(dir / "r.json"));
  EXPECT_EQ(second.exit_code, 0) << second.output;
  EXPECT_EQ(mtimes(dir / "out"), times) << "an up-to-date output was rewritten";
  nlohmann::json report = read_json(dir / "r.json");
  EXPECT_EQ(report["totals"]["converted"], 0) << second.output;
  EXPECT_GE(report["totals"]["up_to_date"], 4);
  EXPECT_NE(second.output.find("converted 0, up to date"), std::string::npos) << second.output;

  // A source of one QC changes: only that model is redone.
  touch_later(dir / "in/crate/crate_open.smd");
  RunResult third =
      run_batch(dir / "in", dir / "out", "--to mdl -j2 --report " + quoted(dir / "r.json"));
  report = read_json(dir / "r.json");
  EXPECT_EQ(report["totals"]["converted"], 1) << third.output;
  EXPECT_EQ(status_of(report, "crate/crate.qc"), "converted");

  RunResult forced =
      run_batch(dir / "in", dir / "out", "--to mdl --force -j2 --report " + quoted(dir / "r.json"));
  EXPECT_EQ(forced.exit_code, 0) << forced.output;
  report = read_json(dir / "r.json");
  EXPECT_EQ(report["totals"]["up_to_date"], 0);
  EXPECT_GE(report["totals"]["converted"], 4);
}

TEST(Batch, OutputsDoNotDependOnJobs) {
  GB_REQUIRE_CORPUS(corpus);
  const fs::path dir = gb::test::scratch_dir("batch_jobs");
  make_mixed_input(dir / "in", corpus, true);
  for (const char* to : {"mdl", "glb", "qc"}) {
    const std::string kind = to;
    run_batch(dir / "in", dir / ("j1_" + kind),
              "--to " + kind + " -j1 --quiet --report " + quoted(dir / ("j1_" + kind + ".json")));
    run_batch(dir / "in", dir / ("j2_" + kind),
              "--to " + kind + " -j2 --quiet --report " + quoted(dir / ("j2_" + kind + ".json")));
    auto one = file_bytes(dir / ("j1_" + kind));
    auto two = file_bytes(dir / ("j2_" + kind));
    EXPECT_FALSE(one.empty());
    EXPECT_EQ(one.size(), two.size()) << kind;
    for (const auto& [path, bytes] : one) {
      auto it = two.find(path);
      ASSERT_NE(it, two.end()) << kind << ": " << path << " missing at -j2";
      EXPECT_TRUE(it->second == bytes) << kind << ": " << path << " differs";
    }
    EXPECT_EQ(without_seconds(read_json(dir / ("j1_" + kind + ".json"))),
              without_seconds(read_json(dir / ("j2_" + kind + ".json"))))
        << kind;
  }
}

TEST(Batch, InterruptLeavesNoTemporaryFiles) {
  GB_REQUIRE_CORPUS(corpus);
  const fs::path dir = gb::test::scratch_dir("batch_interrupt");
  // 900 files (symbolic links), several seconds of work even at the speed of issue #4's
  // converter, so that the interrupt after the first file always finds the batch busy.
  make_replicated_input(dir / "in", corpus, 300);
  RunResult run = run_interrupted(dir / "in", dir / "out", "--to glb -j2");
  EXPECT_EQ(run.exit_code, 130) << run.output;
  EXPECT_NE(run.output.find("interrupted"), std::string::npos) << run.output;
  EXPECT_TRUE(temp_files(dir / "out").empty());
  for (const auto& [path, bytes] : file_bytes(dir / "out"))
    EXPECT_TRUE(is_complete_glb(dir / "out" / path)) << path;
}

TEST(Batch, BadUsage) {
  EXPECT_EQ(run_cli("batch").exit_code, 2);
  EXPECT_EQ(run_cli("batch a b").exit_code, 2);          // --to is required
  EXPECT_EQ(run_cli("batch a b --to obj").exit_code, 2); // not an output kind
  const fs::path dir = gb::test::scratch_dir("batch_usage");
  RunResult missing = run_batch(dir / "absent", dir / "out", "--to mdl");
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_NE(missing.output.find("absent"), std::string::npos) << missing.output;
}

TEST(Batch, OutputFolderInsideTheInputIsNotAnInput) {
  GB_REQUIRE_CORPUS(corpus);
  const fs::path dir = gb::test::scratch_dir("batch_out_inside");
  make_mixed_input(dir / "in", corpus, false);
  RunResult first = run_batch(dir / "in", dir / "in/out", "--to qc -j2");
  ASSERT_EQ(first.exit_code, 0) << first.output;
  RunResult second =
      run_batch(dir / "in", dir / "in/out", "--to qc -j2 --report " + quoted(dir / "r.json"));
  EXPECT_EQ(second.exit_code, 0) << second.output;
  nlohmann::json report = read_json(dir / "r.json");
  for (const auto& file : report["files"])
    EXPECT_NE(file["input"].get<std::string>().rfind("out/", 0), 0u) << file["input"];
  EXPECT_EQ(report["totals"]["converted"], 0) << second.output;
}

TEST(Batch, TakesTheOptionsOfConvert) {
  const fs::path dir = gb::test::scratch_dir("batch_options");
  fs::create_directories(dir / "in");
  fs::copy_file(gb::test::source_dir() / "fixtures/blender/character.glb", dir / "in/hero.glb");
  RunResult run =
      run_batch(dir / "in", dir / "out", "--to mdl -q --max-texture 64 --rebind max-weight");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const RunResult info = gb::test::run_cli("info " + quoted(dir / "out/hero.mdl"));
  EXPECT_NE(info.output.find("64x64"), std::string::npos) << info.output;
  EXPECT_NE(info.output.find("bones: 17"), std::string::npos) << "no helper bones: " << info.output;
  RunResult bad = run_batch(dir / "in", dir / "out2", "--to mdl --rebind nearest");
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
}

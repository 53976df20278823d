// The goldbridge command as a user runs it: exit codes, text and JSON output, error lines.

#include "tests/support/test_support.h"

#include <array>
#include <cstdio>
#include <fstream>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <sys/wait.h>

namespace fs = std::filesystem;

namespace {

using gb::test::quoted;
using gb::test::run_cli;
using gb::test::RunResult;

fs::path crate_qc() {
  return gb::test::source_dir() / "fixtures" / "crate" / "crate.qc";
}

void write_text(const fs::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

} // namespace

TEST(Cli, HelpAndBadUsage) {
  ASSERT_FALSE(gb::test::cli_path().empty()) << "GOLDBRIDGE_CLI is not set (run through ctest)";
  RunResult help = run_cli("--help");
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.output.find("info"), std::string::npos);
  EXPECT_NE(help.output.find("compile"), std::string::npos);
  EXPECT_EQ(run_cli("info --help").exit_code, 0);
  EXPECT_EQ(run_cli("").exit_code, 2);
  EXPECT_EQ(run_cli("frobnicate").exit_code, 2);
  EXPECT_EQ(run_cli("info").exit_code, 2);
}

TEST(Cli, InfoOnTheBundledQc) {
  RunResult text = run_cli("info " + quoted(crate_qc().string()));
  ASSERT_EQ(text.exit_code, 0) << text.output;
  // fixtures/make_crate.py: 2 bones, 24 triangles, one 64x32 texture, idle (2) and open (11).
  EXPECT_NE(text.output.find("bones: 2"), std::string::npos) << text.output;
  EXPECT_NE(text.output.find("triangles: 24"), std::string::npos) << text.output;
  EXPECT_NE(text.output.find("crate.bmp 64x32"), std::string::npos) << text.output;
  EXPECT_NE(text.output.find("idle: 2 frames"), std::string::npos) << text.output;
  EXPECT_NE(text.output.find("open: 11 frames"), std::string::npos) << text.output;

  RunResult json = run_cli("info --json " + quoted(crate_qc().string()));
  ASSERT_EQ(json.exit_code, 0) << json.output;
  auto doc = nlohmann::json::parse(json.output);
  EXPECT_EQ(doc["bone_count"], 2);
  EXPECT_EQ(doc["triangle_count"], 24);
  ASSERT_EQ(doc["sequences"].size(), 2u);
  EXPECT_EQ(doc["sequences"][0]["name"], "idle");
  EXPECT_EQ(doc["sequences"][0]["loop"], true);
  EXPECT_EQ(doc["sequences"][0]["activity"], "ACT_IDLE");
  EXPECT_EQ(doc["sequences"][1]["events"], 1);
  EXPECT_EQ(doc["textures"][0]["width"], 64);
}

TEST(Cli, InfoOnSmdAndBmp) {
  const fs::path dir = crate_qc().parent_path();
  auto smd = nlohmann::json::parse(
      run_cli("info --json " + quoted((dir / "crate_open.smd").string())).output);
  EXPECT_EQ(smd["bone_count"], 2);
  EXPECT_EQ(smd["animations"][0]["frames"], 11);
  auto bmp =
      nlohmann::json::parse(run_cli("info --json " + quoted((dir / "crate.bmp").string())).output);
  EXPECT_EQ(bmp["textures"][0]["height"], 32);
}

TEST(Cli, MalformedInputGivesOneErrorLineWithPosition) {
  const fs::path dir = gb::test::scratch_dir("cli_malformed");
  write_text(dir / "bad.smd",
             "version 1\nnodes\n0 \"root\" -1\nend\nskeleton\ntime 0\n0 1 2\nend\n");
  RunResult result = run_cli("info " + quoted((dir / "bad.smd").string()));
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_NE(result.output.find("bad.smd:7:"), std::string::npos) << result.output;

  RunResult missing = run_cli("info " + quoted((dir / "absent.qc").string()));
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_NE(missing.output.find("absent.qc"), std::string::npos) << missing.output;

  RunResult unsupported = run_cli("info " + quoted((dir / "bad.xyz").string()));
  EXPECT_EQ(unsupported.exit_code, 1);
}

TEST(Cli, FailedCompileLeavesNoOutput) {
  const fs::path dir = gb::test::scratch_dir("cli_no_partial");
  write_text(dir / "broken.qc", "$modelname broken.mdl\n$body body missing_mesh\n");
  RunResult result = run_cli("compile " + quoted((dir / "broken.qc").string()) + " -o " +
                             quoted((dir / "broken.mdl").string()));
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_NE(result.output.find("broken.qc:2"), std::string::npos) << result.output;
  EXPECT_FALSE(fs::exists(dir / "broken.mdl"));
  for (const auto& entry : fs::directory_iterator(dir))
    EXPECT_EQ(entry.path().string().find(".tmp"), std::string::npos) << entry.path();
}

TEST(Cli, CompileTheBundledQcAndReadTheModelBack) {
  const fs::path dir = gb::test::scratch_dir("cli_compile");
  const fs::path mdl = dir / "crate.mdl";
  RunResult compile =
      run_cli("compile -h " + quoted(crate_qc().string()) + " -o " + quoted(mdl.string()));
  ASSERT_EQ(compile.exit_code, 0) << compile.output;
  // -h prints the generated hitboxes as QC lines, as studiomdl's -h does.
  EXPECT_NE(compile.output.find("$hbox 0 \"crate_root\""), std::string::npos) << compile.output;
  EXPECT_NE(compile.output.find("$hbox 0 \"lid\""), std::string::npos) << compile.output;
  auto doc = nlohmann::json::parse(run_cli("info --json " + quoted(mdl.string())).output);
  EXPECT_EQ(doc["bone_count"], 2);
  EXPECT_EQ(doc["triangle_count"], 24);
  ASSERT_EQ(doc["sequences"].size(), 2u);
  EXPECT_EQ(doc["sequences"][1]["frames"], 11);
  EXPECT_EQ(doc["sequences"][0]["activity"], "ACT_IDLE");
  EXPECT_EQ(doc["hitboxes"], 2);
}

TEST(Cli, ConvertToGlbAndDecompileTheCompiledCrate) {
  const fs::path dir = gb::test::scratch_dir("cli_convert");
  const fs::path mdl = dir / "crate.mdl";
  ASSERT_EQ(run_cli("compile -q " + quoted(crate_qc().string()) + " -o " + quoted(mdl.string()))
                .exit_code,
            0);

  RunResult glb =
      run_cli("convert " + quoted(mdl.string()) + " " + quoted((dir / "crate.glb").string()));
  ASSERT_EQ(glb.exit_code, 0) << glb.output;
  auto doc =
      nlohmann::json::parse(run_cli("info --json " + quoted((dir / "crate.glb").string())).output);
  EXPECT_EQ(doc["bone_count"], 2);
  EXPECT_EQ(doc["triangle_count"], 24);
  ASSERT_EQ(doc["sequences"].size(), 2u);
  EXPECT_EQ(doc["sequences"][1]["name"], "open");
  EXPECT_EQ(doc["textures"][0]["width"], 64);

  RunResult decompiled =
      run_cli("decompile " + quoted(mdl.string()) + " " + quoted((dir / "src").string()));
  ASSERT_EQ(decompiled.exit_code, 0) << decompiled.output;
  for (const char* file : {"crate.qc", "crate.bmp", "crate_ref.smd", "idle.smd", "open.smd"})
    EXPECT_TRUE(fs::exists(dir / "src" / file)) << file;
  EXPECT_EQ(run_cli("compile -q " + quoted((dir / "src" / "crate.qc").string()) + " -o " +
                    quoted((dir / "again.mdl").string()))
                .exit_code,
            0);

  RunResult bad =
      run_cli("convert " + quoted(mdl.string()) + " " + quoted((dir / "x.obj").string()));
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_NE(bad.output.find("x.obj"), std::string::npos) << bad.output;
}

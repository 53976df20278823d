// `goldbridge convert` into Half-Life from the command line: .mdl and --to qc, the rebinding
// report, options, and a sidecar QC fragment.
#include "tests/support/test_support.h"

#include <fstream>
#include <gtest/gtest.h>
#include <regex>

namespace gb::test {
namespace {

namespace fs = std::filesystem;

std::string fixture(const std::string& name) {
  return quoted((source_dir() / "fixtures" / "blender" / name).string());
}

TEST(ConvertCli, CharacterToMdlPrintsTheRebinding) {
  const fs::path out = scratch_dir("convert_cli_mdl");
  const RunResult r = run_cli("convert " + fixture("character.glb") + " " +
                              quoted((out / "character.mdl").string()));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("rigid rebinding (helpers)"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("heaviest weight: mean"), std::string::npos);
  EXPECT_NE(r.output.find("256x256"), std::string::npos) << "texture resize reported";
  ASSERT_TRUE(fs::exists(out / "character.mdl"));
  const RunResult info = run_cli("info --json " + quoted((out / "character.mdl").string()));
  EXPECT_EQ(info.exit_code, 0) << info.output;
  EXPECT_NE(info.output.find("\"walk\""), std::string::npos);
}

TEST(ConvertCli, ToQcWritesAProjectThatCompiles) {
  const fs::path out = scratch_dir("convert_cli_qc");
  const RunResult r =
      run_cli("convert " + fixture("character.glb") + " " + quoted(out.string()) + " --to qc");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  ASSERT_TRUE(fs::exists(out / "character.qc"));
  ASSERT_TRUE(fs::exists(out / "character_skin.bmp")) << "8-bit BMP beside the QC";
  const RunResult compile = run_cli("compile " + quoted((out / "character.qc").string()) + " -o " +
                                    quoted((out / "compiled.mdl").string()));
  EXPECT_EQ(compile.exit_code, 0) << compile.output;
  EXPECT_TRUE(fs::exists(out / "compiled.mdl"));
}

TEST(ConvertCli, OptionsAreCheckedAndUsed) {
  const fs::path out = scratch_dir("convert_cli_options");
  const RunResult bad = run_cli("convert " + fixture("character.glb") + " " +
                                quoted((out / "x.mdl").string()) + " --rebind=nearest");
  EXPECT_NE(bad.exit_code, 0);
  EXPECT_NE(bad.output.find("nearest"), std::string::npos) << bad.output;
  EXPECT_FALSE(fs::exists(out / "x.mdl"));
  const RunResult small =
      run_cli("convert " + fixture("character.glb") + " " + quoted((out / "small.mdl").string()) +
              " --rebind max-weight --max-texture 64");
  ASSERT_EQ(small.exit_code, 0) << small.output;
  EXPECT_NE(small.output.find("rigid rebinding (max-weight)"), std::string::npos) << small.output;
  EXPECT_NE(small.output.find("64x64"), std::string::npos) << small.output;
}

TEST(ConvertCli, SidecarFragmentBesideTheInputIsApplied) {
  const fs::path dir = scratch_dir("convert_cli_sidecar");
  fs::copy_file(source_dir() / "fixtures" / "blender" / "character.glb", dir / "hero.glb",
                fs::copy_options::overwrite_existing);
  std::ofstream(dir / "hero.qci")
      << "$sequence walk walk LX ACT_WALK 1 { event 1004 12 \"common/npc_step1.wav\" }\n";
  const RunResult r = run_cli("convert " + quoted((dir / "hero.glb").string()) + " " +
                              quoted((dir / "hero.mdl").string()));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("applied"), std::string::npos);
  const RunResult info = run_cli("info --json " + quoted((dir / "hero.mdl").string()));
  EXPECT_NE(info.output.find("ACT_WALK"), std::string::npos) << info.output.substr(0, 2000);
  std::ofstream(dir / "hero.qci") << "$sequence run run\n";
  const RunResult wrong = run_cli("convert " + quoted((dir / "hero.glb").string()) + " " +
                                  quoted((dir / "bad.mdl").string()));
  EXPECT_EQ(wrong.exit_code, 1);
  EXPECT_NE(wrong.output.find("hero.qci:1"), std::string::npos) << wrong.output;
  EXPECT_FALSE(fs::exists(dir / "bad.mdl"));
}

} // namespace
} // namespace gb::test

namespace gb::test {
namespace {

TEST(ConvertCli, HelperBonesStayMarkedInAGltfExportOfTheConvertedModel) {
  const fs::path out = scratch_dir("convert_cli_helpers");
  ASSERT_EQ(run_cli("convert " + fixture("character.glb") + " " + quoted((out / "c.mdl").string()))
                .exit_code,
            0);
  const RunResult r = run_cli("convert " + quoted((out / "c.mdl").string()) + " " +
                              quoted((out / "c.gltf").string()));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::ifstream in(out / "c.gltf");
  const std::string json((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_TRUE(std::regex_search(json, std::regex(R"("extras"\s*:\s*\{\s*"helper"\s*:\s*true)")));
  EXPECT_NE(json.find("helper_"), std::string::npos);
}

} // namespace
} // namespace gb::test

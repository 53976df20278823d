// Every glTF, FBX and OBJ sample of ../shared/corpus converted into a Half-Life model, or
// refused with an error that names the file.
#include "core/error.h"
#include "core/strings.h"
#include "tests/convert_to_hl/convert_support.h"
#include "tests/support/test_support.h"

#include <algorithm>
#include <cstdio>
#include <gtest/gtest.h>

namespace gb::test {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> modern_files(const fs::path& corpus) {
  std::vector<fs::path> files;
  for (const char* dir : {"gltf", "fbx", "obj"})
    for (const auto& entry : fs::recursive_directory_iterator(corpus / dir)) {
      const std::string ext = to_lower_ascii(entry.path().extension().string());
      if (entry.is_regular_file() &&
          (ext == ".glb" || ext == ".gltf" || ext == ".fbx" || ext == ".obj"))
        files.push_back(entry.path());
    }
  std::sort(files.begin(), files.end());
  return files;
}

TEST(ConvertCorpus, EveryModernSampleBecomesAGameReadyModelOrAClearError) {
  GB_REQUIRE_CORPUS(corpus);
  const std::vector<fs::path> files = modern_files(corpus);
  ASSERT_GE(files.size(), 25u);
  const fs::path out = scratch_dir("convert_corpus");
  int converted = 0;
  for (const fs::path& file : files) {
    SCOPED_TRACE(file.string());
    const fs::path relative = fs::relative(file, corpus);
    try {
      const Conversion c = convert_to_mdl(file, out / relative.parent_path());
      check_game_ready(c);
      const SkinningComparison s = compare_with_source_skinning(c);
      EXPECT_TRUE(s.problems.empty()) << s.problems.front();
      EXPECT_LE(s.max, c.report.rebind.result.max + 0.1);
      std::printf("%-55s bones %3zu seqs %2zu textures %zu  rebind mean %.3f max %.3f "
                  "(heaviest weight %.3f / %.3f, %d helpers)  posed max %.3f\n",
                  relative.string().c_str(), c.model.bones.size(), c.model.sequences.size(),
                  c.model.textures.size(), c.report.rebind.result.mean, c.report.rebind.result.max,
                  c.report.rebind.max_weight.mean, c.report.rebind.max_weight.max,
                  c.report.rebind.helper_bones, s.max);
      ++converted;
    } catch (const Error& e) {
      // A refusal must say which file and why; nothing may be left behind.
      EXPECT_NE(std::string(e.what()).find(file.filename().string()), std::string::npos)
          << e.what();
      EXPECT_FALSE(fs::exists(out / relative.parent_path() / (file.stem().string() + ".mdl")));
      std::printf("%-55s refused: %s\n", relative.string().c_str(), e.what());
    }
  }
  EXPECT_GE(converted, int(files.size()) - 4) << "most samples are convertible";
}

} // namespace
} // namespace gb::test

namespace gb::test {
namespace {

TEST(ConvertCorpus, FoxFitsASmallBoneLimitByMergingItsCheapestBones) {
  GB_REQUIRE_CORPUS(corpus);
  GoldsrcOptions options;
  options.max_bones = 16; // Fox has 24 joints
  const Conversion c =
      convert_to_mdl(corpus / "gltf/Fox/Fox.glb", scratch_dir("convert_fox_16"), options);
  check_game_ready(c);
  EXPECT_LE(c.model.bones.size(), 16u);
  EXPECT_EQ(c.report.rebind.helper_bones, 0) << "no budget left for helpers";
  int merges = 0;
  for (const std::string& line : c.report.lines)
    if (line.find("merged into") != std::string::npos) {
      ++merges;
      EXPECT_NE(line.find("mean error"), std::string::npos) << line;
    }
  EXPECT_GE(merges, 8);
  EXPECT_EQ(c.model.sequences.size(), 3u);
}

} // namespace
} // namespace gb::test

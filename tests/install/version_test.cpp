// `goldbridge --version`: the project's version, then every library it was built with.

#include "tests/support/test_support.h"

#include <gtest/gtest.h>
#include <regex>
#include <sstream>

namespace {

using gb::test::run_cli;

} // namespace

TEST(Version, NamesTheProjectAndEveryLibraryWithItsVersion) {
  ASSERT_FALSE(gb::test::cli_path().empty()) << "GOLDBRIDGE_CLI is not set (run through ctest)";
  const gb::test::RunResult run = run_cli("--version");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  std::istringstream lines(run.output);
  std::string first;
  std::getline(lines, first);
  EXPECT_EQ(first, "goldbridge " GOLDBRIDGE_TEST_VERSION);
  for (const char* library : {"Assimp", "OpenImageIO", "tinygltf", "libpng", "zlib",
                              "libimagequant", "GLM", "nlohmann-json", "CLI11", "meshoptimizer"}) {
    const std::regex line(std::string("(^|\n)  ") + library + " [0-9]+\\.[0-9]+(\\.[0-9]+)*\n");
    EXPECT_TRUE(std::regex_search(run.output, line)) << library << " missing in:\n" << run.output;
  }
}

TEST(Version, NeedsNoCommandAndIsListedInTheHelp) {
  ASSERT_FALSE(gb::test::cli_path().empty()) << "GOLDBRIDGE_CLI is not set (run through ctest)";
  const gb::test::RunResult help = run_cli("--help");
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.output.find("--version"), std::string::npos) << help.output;
  // Still bad usage without a command; --version after a command is not a command's option.
  EXPECT_EQ(run_cli("").exit_code, 2);
  EXPECT_EQ(run_cli("info --version").exit_code, 2);
}

// The installed goldbridge: `cmake --install` gives a tree that works once moved elsewhere, and
// scripts/make-deb.sh a package whose Depends are Debian's runtime packages and whose files,
// unpacked into a scratch root, convert the demo input. Both find the OpenImageIO module from
// the program's own place (importers/image/image_reader.cpp): the OBJ's PNG texture needs it.

#include "tests/support/test_support.h"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <sstream>

namespace fs = std::filesystem;

namespace {

using gb::test::run_shell;
using gb::test::RunResult;

const char* const kModule = "lib/goldbridge/libgoldbridge_image_oiio.so";

fs::path build_dir() {
  return fs::path(GOLDBRIDGE_BINARY_DIR);
}
fs::path fixture(const std::string& name) {
  return gb::test::source_dir() / "fixtures" / "blender" / name;
}

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// Runs an installed goldbridge from a scratch working folder, as a user would: the demo's
// glTF (scripts/demo.sh) and the OBJ whose PNG texture only the image module decodes.
void expect_converts_demo_inputs(const fs::path& program, const fs::path& work) {
  const std::string gb = gb::test::quoted(program.string());
  const RunResult glb =
      run_shell("cd " + gb::test::quoted(work.string()) + " && " + gb + " convert " +
                gb::test::quoted(fixture("character.glb").string()) + " character.mdl");
  EXPECT_EQ(glb.exit_code, 0) << glb.output;
  EXPECT_TRUE(fs::is_regular_file(work / "character.mdl"));
  const RunResult info =
      run_shell(gb + " info " + gb::test::quoted((work / "character.mdl").string()));
  EXPECT_EQ(info.exit_code, 0) << info.output;
  EXPECT_TRUE(contains(info.output, "walk")) << info.output;

  const RunResult obj =
      run_shell("cd " + gb::test::quoted(work.string()) + " && " + gb + " convert " +
                gb::test::quoted(fixture("prop.obj").string()) + " prop.mdl");
  EXPECT_EQ(obj.exit_code, 0) << obj.output;
  EXPECT_FALSE(contains(obj.output, "cannot load the image decoder")) << obj.output;
  EXPECT_TRUE(contains(obj.output, "wood.bmp 64x64 -> 64x64")) << obj.output;
}

} // namespace

TEST(InstallTree, WorksMovedAwayFromItsPrefix) {
  const fs::path scratch = gb::test::scratch_dir("install_tree");
  const fs::path prefix = scratch / "prefix";
  const RunResult install = run_shell(gb::test::quoted(GOLDBRIDGE_TEST_CMAKE) + " --install " +
                                      gb::test::quoted(build_dir().string()) + " --prefix " +
                                      gb::test::quoted(prefix.string()));
  ASSERT_EQ(install.exit_code, 0) << install.output;
  const fs::path moved = scratch / "elsewhere" / "goldbridge";
  fs::create_directories(moved.parent_path());
  fs::rename(prefix, moved);

  EXPECT_TRUE(fs::is_regular_file(moved / "bin/goldbridge"));
  EXPECT_TRUE(fs::is_regular_file(moved / kModule));
  EXPECT_TRUE(fs::is_regular_file(moved / "share/doc/goldbridge/README.md"));
  EXPECT_TRUE(fs::is_regular_file(moved / "share/doc/goldbridge/LICENSE"));
  const std::string man = read_text(moved / "share/man/man1/goldbridge.1");
  EXPECT_TRUE(contains(man, ".SH NAME")) << man;
  EXPECT_TRUE(contains(man, ".SS convert")) << man;
  EXPECT_TRUE(contains(man, "--max-input-size")) << man;

  fs::create_directories(scratch / "work");
  expect_converts_demo_inputs(moved / "bin/goldbridge", scratch / "work");
}

TEST(DebPackage, DependsOnDebianPackagesAndRunsFromAScratchRoot) {
  if (run_shell("command -v dpkg-deb && command -v dpkg-shlibdeps").exit_code != 0)
    GTEST_SKIP() << "dpkg-deb or dpkg-shlibdeps missing (dpkg-dev): not a Debian machine";
  const fs::path scratch = gb::test::scratch_dir("deb_package");
  const RunResult made = run_shell(
      "bash " + gb::test::quoted((gb::test::source_dir() / "scripts/make-deb.sh").string()) + " " +
      gb::test::quoted(build_dir().string()) + " " + gb::test::quoted((scratch / "deb").string()));
  ASSERT_EQ(made.exit_code, 0) << made.output;
  std::string package;
  for (const fs::directory_entry& entry : fs::directory_iterator(scratch / "deb"))
    if (entry.path().extension() == ".deb") package = entry.path().string();
  ASSERT_FALSE(package.empty()) << made.output;
  EXPECT_TRUE(
      contains(fs::path(package).filename().string(), "goldbridge_" GOLDBRIDGE_TEST_VERSION "_"))
      << package;

  const RunResult info =
      run_shell("dpkg-deb --field " + gb::test::quoted(package) + " Package Depends");
  ASSERT_EQ(info.exit_code, 0) << info.output;
  EXPECT_TRUE(contains(info.output, "Package: goldbridge")) << info.output;
  for (const char* runtime : {"libassimp5", "libopenimageio2.4", "libpng16-16", "libimagequant0",
                              "libtinygltf2d", "libstdc++6"})
    EXPECT_TRUE(contains(info.output, runtime)) << runtime << " not in " << info.output;
  EXPECT_FALSE(contains(info.output, "-dev")) << info.output;

  const RunResult contents = run_shell("dpkg-deb --contents " + gb::test::quoted(package));
  ASSERT_EQ(contents.exit_code, 0) << contents.output;
  for (const char* file :
       {"./usr/bin/goldbridge", "./usr/lib/goldbridge/libgoldbridge_image_oiio.so",
        "./usr/share/doc/goldbridge/copyright", "./usr/share/doc/goldbridge/README.md",
        "./usr/share/man/man1/goldbridge.1.gz"})
    EXPECT_TRUE(contains(contents.output, file)) << file << " not in " << contents.output;

  const fs::path root = scratch / "root";
  const RunResult unpacked =
      run_shell("dpkg -x " + gb::test::quoted(package) + " " + gb::test::quoted(root.string()));
  ASSERT_EQ(unpacked.exit_code, 0) << unpacked.output;
  fs::create_directories(scratch / "work");
  expect_converts_demo_inputs(root / "usr/bin/goldbridge", scratch / "work");
}

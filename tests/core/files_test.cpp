// core/files.h on a scratch folder: case-insensitive lookup as real model sources need it, and
// atomic writes that never leave a temporary file or a half-written target behind.
#include "core/error.h"
#include "core/files.h"
#include "tests/support/test_support.h"

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

namespace {

namespace fs = std::filesystem;

void touch(const fs::path& path, const std::string& text = "x") {
  fs::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary) << text;
}

std::string slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// Temporary files, and old outputs moved aside during a replacement.
int count_temp_files(const fs::path& dir) {
  int count = 0;
  for (const auto& entry : fs::directory_iterator(dir))
    if (const std::string name = entry.path().filename().string();
        name.find(".tmp-") != std::string::npos || name.find(".old-") != std::string::npos)
      ++count;
  return count;
}

TEST(Files, FindFileIgnoreCaseMatchesEveryComponent) {
  fs::path root = gb::test::scratch_dir("files_find");
  touch(root / "Models" / "Cube" / "CUBE.bmp");
  auto found = gb::find_file_ignore_case(root, "models\\cube\\cube.BMP");
  ASSERT_TRUE(found.has_value());
  EXPECT_EQ(*found, (root / "Models" / "Cube" / "CUBE.bmp").lexically_normal());
  auto forward = gb::find_file_ignore_case(root, "MODELS/CUBE/cube.bmp");
  ASSERT_TRUE(forward.has_value());
  EXPECT_EQ(*forward, *found);
  auto dotted = gb::find_file_ignore_case(root / "Models", "../models/./cube/Cube.Bmp");
  ASSERT_TRUE(dotted.has_value());
  EXPECT_TRUE(fs::equivalent(*dotted, *found));
  EXPECT_FALSE(gb::find_file_ignore_case(root, "models/cube/sphere.bmp").has_value());
  EXPECT_FALSE(gb::find_file_ignore_case(root, "nothing/cube.bmp").has_value());
}

TEST(Files, FindFileIgnoreCasePrefersExactThenLexicographicallyFirst) {
  fs::path root = gb::test::scratch_dir("files_prefer");
  touch(root / "skin.bmp", "lower");
  touch(root / "SKIN.bmp", "upper");
  touch(root / "Skin.bmp", "title");
  EXPECT_EQ(gb::find_file_ignore_case(root, "Skin.bmp")->filename(), "Skin.bmp");
  EXPECT_EQ(gb::find_file_ignore_case(root, "skin.bmp")->filename(), "skin.bmp");
  // No exact match: "SKIN.bmp" < "Skin.bmp" < "skin.bmp" in byte order.
  EXPECT_EQ(gb::find_file_ignore_case(root, "sKiN.BMP")->filename(), "SKIN.bmp");
}

TEST(Files, WriteFileAtomicWritesAndReplacesWithoutTempFiles) {
  fs::path dir = gb::test::scratch_dir("files_atomic");
  fs::path target = dir / "out.bin";
  std::string first("first\0with nul", 14);
  gb::write_file_atomic(target, first);
  EXPECT_EQ(slurp(target), first);
  EXPECT_EQ(gb::read_file(target), first);
  // Keep a second name for the old file: a replacement by rename leaves it intact, an in-place
  // rewrite would change it too.
  fs::create_hard_link(target, dir / "old.bin");
  gb::write_file_atomic(target, "second, longer than the first one");
  EXPECT_EQ(slurp(target), "second, longer than the first one");
  EXPECT_EQ(slurp(dir / "old.bin"), first);
  EXPECT_FALSE(fs::equivalent(target, dir / "old.bin"));
  EXPECT_EQ(count_temp_files(dir), 0);
}

TEST(Files, WriteFileAtomicFailureLeavesNothingBehind) {
  fs::path dir = gb::test::scratch_dir("files_atomic_fail");
  // Renaming a file over a non-empty folder fails: the temporary file must be removed.
  touch(dir / "target" / "inside.txt");
  EXPECT_THROW(gb::write_file_atomic(dir / "target", "data"), gb::Error);
  EXPECT_EQ(count_temp_files(dir), 0);
  EXPECT_EQ(slurp(dir / "target" / "inside.txt"), "x");
  // A missing folder: cannot open, error names the file.
  try {
    gb::write_file_atomic(dir / "missing" / "f.bin", "data");
    ADD_FAILURE() << "no error";
  } catch (const gb::Error& e) {
    EXPECT_NE(std::string(e.what()).find("f.bin"), std::string::npos) << e.what();
  }
}

TEST(Files, ReadFileNamesAMissingFile) {
  fs::path dir = gb::test::scratch_dir("files_read");
  try {
    gb::read_file(dir / "absent.smd");
    ADD_FAILURE() << "no error";
  } catch (const gb::Error& e) {
    EXPECT_NE(std::string(e.what()).find("absent.smd"), std::string::npos) << e.what();
  }
}

TEST(Files, NormalizeSeparators) {
  EXPECT_EQ(gb::normalize_separators("a\\b/c\\\\d"), "a/b/c//d");
}

} // namespace

#include "tests/malformed/malformed_support.h"

#include "core/files.h"
#include "tests/support/test_support.h"

#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <regex>

namespace gb::test {

namespace fs = std::filesystem;

namespace {

// A hang is a failure too: the command is killed after this many seconds (sanitized builds
// are slower, but no case needs more than a second there).
constexpr int kTimeoutSeconds = 20;

std::string escaped_for_regex(const std::string& text) {
  static const std::regex special(R"([.^$|()\[\]{}*+?\\])");
  return std::regex_replace(text, special, R"(\$&)");
}

std::regex position_pattern(const std::string& file, Position position) {
  const std::string name = escaped_for_regex(file);
  switch (position) {
  case Position::kLine:
    return std::regex(name + R"(:\d+(:\d+)?:)");
  case Position::kByte:
    return std::regex(name + R"(: byte \d+)");
  case Position::kObject:
    return std::regex(
        name +
        R"([^\n]*\b(accessor|buffer view|bufferView|buffer|image|texture|mesh|node)( |\[)\d+)");
  case Position::kNone:
    break;
  }
  return std::regex(name);
}

} // namespace

void expect_clean_failure(const MalformedCase& c) {
  SCOPED_TRACE(c.label);
  ASSERT_FALSE(cli_path().empty()) << "GOLDBRIDGE_CLI is not set";
  const RunResult run = run_shell("timeout -k 5 " + std::to_string(kTimeoutSeconds) + " " +
                                  quoted(cli_path().string()) + " " + c.arguments);
  EXPECT_NE(run.exit_code, 124) << "hung (killed after " << kTimeoutSeconds << " s)";
  EXPECT_EQ(run.exit_code, 1) << run.output;
  const std::string file_name = fs::path(c.file).filename().string();
  EXPECT_TRUE(std::regex_search(run.output, position_pattern(file_name, c.position)))
      << "the message does not name " << file_name << " and where: " << run.output;
  EXPECT_EQ(run.output.find("Sanitizer"), std::string::npos) << run.output;
  EXPECT_EQ(run.output.find("runtime error"), std::string::npos) << run.output;
  if (!c.output_dir.empty())
    for (const auto& entry : fs::recursive_directory_iterator(c.output_dir))
      ADD_FAILURE() << "left behind in the output folder: " << entry.path();
}

void expect_info_and_convert_fail(const std::string& label, const fs::path& input,
                                  const std::string& output_name, Position position,
                                  const fs::path& out_dir) {
  expect_clean_failure(
      {label + " info", "info " + quoted(input.string()), input.string(), position, out_dir});
  expect_clean_failure(
      {label + " convert",
       "convert " + quoted(input.string()) + " " + quoted((out_dir / output_name).string()),
       input.string(), position, out_dir});
}

CaseDirs case_dirs(const std::string& name) {
  const fs::path root = scratch_dir("malformed/" + name);
  CaseDirs dirs{root / "in", root / "out"};
  fs::create_directories(dirs.in);
  fs::create_directories(dirs.out);
  return dirs;
}

void write_bytes(const fs::path& path, const std::string& bytes) {
  fs::create_directories(path.parent_path());
  std::ofstream out(path, std::ios::binary);
  out.write(bytes.data(), std::streamsize(bytes.size()));
}

const std::string& crate_mdl() {
  static const std::string bytes = [] {
    const fs::path dir = scratch_dir("malformed/crate");
    const RunResult run =
        run_cli("compile " + quoted((source_dir() / "fixtures/crate/crate.qc").string()) +
                " -q -o " + quoted((dir / "crate.mdl").string()));
    EXPECT_EQ(run.exit_code, 0) << run.output;
    return run.exit_code == 0 ? gb::read_file(dir / "crate.mdl") : std::string();
  }();
  return bytes;
}

const std::string& crate_glb() {
  static const std::string bytes = [] {
    if (crate_mdl().empty()) return std::string();
    const fs::path dir = scratch_dir("malformed/crate_glb");
    write_bytes(dir / "crate.mdl", crate_mdl());
    const RunResult converted = run_cli("convert " + quoted((dir / "crate.mdl").string()) + " " +
                                        quoted((dir / "crate.glb").string()));
    EXPECT_EQ(converted.exit_code, 0) << converted.output;
    return converted.exit_code == 0 ? gb::read_file(dir / "crate.glb") : std::string();
  }();
  return bytes;
}

uint32_t u32(const std::string& bytes, size_t at) {
  uint32_t value = 0;
  std::memcpy(&value, bytes.data() + at, 4);
  return value;
}

void put32(std::string& out, uint32_t value) {
  out.append(reinterpret_cast<const char*>(&value), 4);
}

} // namespace gb::test

// Inputs nested deeper than any real file (issue #12): glTF JSON (a .gltf, a .glb's JSON
// chunk) that overflowed tinygltf's recursive parser, ASCII FBX blocks, QC $sequence blocks,
// and QCs whose includes multiply. Each must fail naming the file and the byte or line, with
// status 1 and nothing written; string contents never count as nesting.
#include "core/files.h"
#include "tests/malformed/malformed_support.h"
#include "tests/support/test_support.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>

namespace {

namespace fs = std::filesystem;
using namespace gb::test;

constexpr int kHostileDepth = 20000; // crashed info, convert and batch before the bound

// The crate's glb with `json` (which must keep the glb's own JSON valid) as its JSON chunk.
std::string glb_with_json(std::string json) {
  const std::string& glb = crate_glb();
  uint32_t json_length = 0;
  std::memcpy(&json_length, glb.data() + 12, 4);
  const std::string rest = glb.substr(20 + json_length); // the BIN chunk with its header
  json.append((4 - json.size() % 4) % 4, ' ');
  std::string out = "glTF";
  put32(out, 2);
  put32(out, uint32_t(20 + json.size() + rest.size()));
  put32(out, uint32_t(json.size()));
  return out + "JSON" + json + rest;
}

std::string crate_json() {
  const std::string& glb = crate_glb();
  uint32_t json_length = 0;
  std::memcpy(&json_length, glb.data() + 12, 4);
  std::string json = glb.substr(20, json_length);
  while (!json.empty() && json.back() == ' ') json.pop_back();
  return json;
}

// The crate's JSON with a root `extras` member holding `value` (inserted after the first `{`).
std::string with_extras(const std::string& value) {
  std::string json = crate_json();
  return json.insert(1, "\"extras\":" + value + ",");
}

std::string nested_arrays(int depth) {
  return std::string(size_t(depth), '[') + std::string(size_t(depth), ']');
}

TEST(MalformedDepth, GlbJsonNestedTwentyThousandLevels) {
  ASSERT_FALSE(crate_glb().empty());
  const CaseDirs dirs = case_dirs("depth/glb");
  const fs::path input = dirs.in / "deep.glb";
  write_bytes(input, glb_with_json(with_extras(nested_arrays(kHostileDepth))));
  expect_info_and_convert_fail("deep glb", input, "deep.mdl", Position::kByte, dirs.out);
  const RunResult run = run_cli("info " + quoted(input.string()));
  EXPECT_NE(run.output.find("nested deeper than"), std::string::npos) << run.output;
}

TEST(MalformedDepth, GltfNestedObjectsAndBatchGoesOn) {
  ASSERT_FALSE(crate_glb().empty());
  const CaseDirs dirs = case_dirs("depth/gltf");
  std::string objects;
  for (int i = 0; i < kHostileDepth; ++i) objects += "{\"a\":";
  objects += "1" + std::string(size_t(kHostileDepth), '}');
  // A .gltf with its buffer embedded is the .glb's JSON with a data: URI; simpler: the glb's
  // own JSON chunk works as a .gltf once the bound refuses it before any buffer is read.
  const fs::path input = dirs.in / "deep.gltf";
  write_bytes(input, with_extras(objects));
  expect_info_and_convert_fail("deep gltf", input, "deep.mdl", Position::kByte, dirs.out);
  // A batch goes on past it: the crate beside it converts, the summary names the deep file.
  write_bytes(dirs.in / "good.glb", crate_glb());
  const fs::path out = dirs.out / "batch";
  const RunResult batch =
      run_cli("batch " + quoted(dirs.in.string()) + " " + quoted(out.string()) + " --to mdl -j 2");
  EXPECT_EQ(batch.exit_code, 1) << batch.output;
  EXPECT_TRUE(fs::exists(out / "good.mdl")) << batch.output;
  EXPECT_NE(batch.output.find("deep.gltf: byte"), std::string::npos) << batch.output;
  fs::remove_all(out);
}

TEST(MalformedDepth, BracketsInsideStringsAreNotNesting) {
  ASSERT_FALSE(crate_glb().empty());
  const CaseDirs dirs = case_dirs("depth/strings");
  const fs::path input = dirs.in / "strings.glb";
  // 30,000 brackets and escaped quotes inside one string: not nesting at all.
  std::string text;
  for (int i = 0; i < 30000; ++i) text += i % 100 == 0 ? "\\\"[" : "[{";
  write_bytes(input, glb_with_json(with_extras("{\"text\":\"" + text +
                                               "\",\"deep\":" + nested_arrays(200) + "}")));
  const RunResult run = run_cli("info " + quoted(input.string()));
  EXPECT_EQ(run.exit_code, 0) << run.output;
}

TEST(MalformedDepth, AsciiFbxBlocksNestedTwentyThousandLevels) {
  const CaseDirs dirs = case_dirs("depth/fbx");
  const fs::path input = dirs.in / "deep.fbx";
  std::string fbx = "; FBX 7.4.0 project file\n; a comment with { braces { that do not count\n"
                    "FBXHeaderExtension:  {\n\tFBXHeaderVersion: 1003\n}\nObjects:  {\n";
  for (int i = 0; i < kHostileDepth; ++i) fbx += "Model: \"{\", \"Mesh\" {\n";
  fbx += std::string(size_t(kHostileDepth), '}') + "\n}\n";
  write_bytes(input, fbx);
  expect_info_and_convert_fail("deep ascii fbx", input, "deep.mdl", Position::kByte, dirs.out);
}

std::string crate_file(const char* name) {
  return gb::read_file(source_dir() / "fixtures/crate" / name);
}

void write_crate(const CaseDirs& dirs, const std::string& qc) {
  for (const char* name : {"crate.bmp", "crate_ref.smd", "crate_idle.smd", "crate_open.smd"})
    write_bytes(dirs.in / name, crate_file(name));
  write_bytes(dirs.in / "crate.qc", qc);
}

void expect_compile_fails(const std::string& label, const CaseDirs& dirs, const std::string& blamed,
                          const std::string& phrase) {
  const fs::path qc = dirs.in / "crate.qc";
  expect_clean_failure(
      {label,
       "compile " + quoted(qc.string()) + " -q -o " + quoted((dirs.out / "crate.mdl").string()),
       blamed, Position::kLine, dirs.out});
  const RunResult run = run_cli("compile " + quoted(qc.string()) + " -q -o " +
                                quoted((dirs.out / "crate.mdl").string()));
  EXPECT_NE(run.output.find(phrase), std::string::npos) << run.output;
}

TEST(MalformedDepth, QcSequenceBlocksNestedTooDeep) {
  const CaseDirs dirs = case_dirs("depth/qc_blocks");
  std::string qc = crate_file("crate.qc");
  qc += "\n$sequence deep \"crate_idle\" " + std::string(300, '{') + "\n" + std::string(300, '}') +
        "\n";
  write_crate(dirs, qc);
  expect_compile_fails("qc blocks", dirs, "crate.qc", "nested deeper than");
}

TEST(MalformedDepth, QcIncludesThatMultiply) {
  const CaseDirs dirs = case_dirs("depth/qc_includes");
  // Level k's file includes level k+1's file 20 times: 20^6 files to read without a total cap.
  for (int level = 1; level <= 6; ++level) {
    std::string text = "// level " + std::to_string(level) + "\n";
    if (level < 6)
      for (int i = 0; i < 20; ++i) text += "$include \"l" + std::to_string(level + 1) + ".qci\"\n";
    write_bytes(dirs.in / ("l" + std::to_string(level) + ".qci"), text);
  }
  write_crate(dirs, crate_file("crate.qc") + "\n$include \"l1.qci\"\n");
  expect_compile_fails("multiplying includes", dirs, "l5.qci", "included files in all");
  const RunResult run = run_cli("info " + quoted((dirs.in / "crate.qc").string()));
  EXPECT_NE(run.output.find("include chain: "), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("crate.qc > "), std::string::npos) << run.output;
}

TEST(MalformedDepth, QcIncludesWithTooMuchText) {
  const CaseDirs dirs = case_dirs("depth/qc_text");
  // 40 includes of one 2 MiB file: 80 MiB of QC text in all, more than the 64 MiB bound.
  write_bytes(dirs.in / "big.qci", "// big\n" + std::string(size_t(2) << 20, ' ') + "\n");
  std::string qc = crate_file("crate.qc") + "\n";
  for (int i = 0; i < 40; ++i) qc += "$include \"big.qci\"\n";
  write_crate(dirs, qc);
  expect_compile_fails("too much included text", dirs, "crate.qc", "MiB of QC text in all");
}

} // namespace

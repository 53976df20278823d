// Names (issue #12). Messages name the file the user gave: not the name a model's header holds
// (`headcrab.mdl` inside `hc_amp.mdl`), not the output being written (`rel.mdl` for
// `rel.gltf`); a failed write says why. And decompiled sources compile back whatever names
// the model's bytes held (an empty or 32-byte sequence label, a 64-byte texture name without
// its NUL, a bone name with a quote): each is renamed and reported.
#include "core/files.h"
#include "formats/mdl/mdl_layout.h"
#include "tests/malformed/malformed_support.h"
#include "tests/malformed/mdl_damage.h"
#include "tests/support/test_support.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstddef>
#include <cstring>
#include <functional>

namespace {

namespace fs = std::filesystem;
using namespace gb::test;

// `mdl` with its header name (64 bytes at offset 8) set to `name`.
std::string with_header_name(std::string mdl, const std::string& name) {
  std::memset(mdl.data() + 8, 0, 64);
  std::memcpy(mdl.data() + 8, name.data(), name.size());
  return mdl;
}

TEST(MalformedNames, DamagedModelsAreNamedByTheirFileNotTheirHeader) {
  ASSERT_FALSE(crate_mdl().empty());
  const std::string renamed = with_header_name(crate_mdl(), "models/headcrab.mdl");
  const CaseDirs dirs = case_dirs("names/header");
  std::vector<DamagedFile> cases = counts_times_1000(renamed);
  for (DamagedFile& extra : negative_sizes(renamed)) cases.push_back(std::move(extra));
  int failures = 0;
  for (const DamagedFile& damaged : cases) {
    const fs::path input = dirs.in / ("hc_amp_" + damaged.label + ".mdl");
    write_bytes(input, damaged.bytes);
    for (const std::string& command :
         {"info " + quoted(input.string()),
          "convert " + quoted(input.string()) + " " + quoted((dirs.out / "x.glb").string())}) {
      const RunResult run = run_cli(command);
      if (run.exit_code == 0) continue; // some counts x1000 stay within what the file holds
      ++failures;
      EXPECT_EQ(run.output.find("headcrab.mdl"), std::string::npos)
          << damaged.label << ": " << run.output;
      EXPECT_NE(run.output.find(input.filename().string()), std::string::npos)
          << damaged.label << ": " << run.output;
    }
  }
  EXPECT_GT(failures, 0);
  fs::remove_all(dirs.out);
}

TEST(MalformedNames, ConvertErrorsNameTheInputNotTheOutput) {
  // The character with every node name 47 bytes long: the compiler refuses the bone names, and
  // the message must name rel.glb, which the user gave, not rel.mdl, which was being written.
  const std::string glb = gb::read_file(source_dir() / "fixtures/blender/character.glb");
  uint32_t length = 0;
  std::memcpy(&length, glb.data() + 12, 4);
  nlohmann::json document = nlohmann::json::parse(glb.substr(20, length));
  for (auto& node : document["nodes"])
    if (node.contains("name"))
      node["name"] = node["name"].get<std::string>() + std::string(40, 'x');
  std::string text = document.dump();
  text.append((4 - text.size() % 4) % 4, ' ');
  const std::string rest = glb.substr(20 + length);
  std::string out = "glTF";
  put32(out, 2);
  put32(out, uint32_t(20 + text.size() + rest.size()));
  put32(out, uint32_t(text.size()));
  const CaseDirs dirs = case_dirs("names/rel");
  const fs::path input = dirs.in / "rel.glb";
  write_bytes(input, out + "JSON" + text + rest);
  const RunResult run =
      run_cli("convert " + quoted(input.string()) + " " + quoted((dirs.out / "rel.mdl").string()));
  EXPECT_EQ(run.exit_code, 1) << run.output;
  EXPECT_NE(run.output.find("rel.glb: bone name"), std::string::npos) << run.output;
  EXPECT_EQ(run.output.find("rel.mdl:"), std::string::npos) << run.output;
}

TEST(MalformedNames, TooManyPosesNameTheFileNotTheHeader) {
  // The issue's own case: headcrab.mdl with every sequence at 65536 frames, saved as
  // hc_amp.mdl: "43712512 bone poses" was reported for "headcrab.mdl", the header's name.
  GB_REQUIRE_CORPUS(corpus);
  std::string mdl = gb::read_file(corpus / "reference-mdl/headcrab.mdl");
  gb::mdl::Header header;
  std::memcpy(&header, mdl.data(), sizeof header);
  for (int s = 0; s < header.numseq; ++s) {
    const size_t at = size_t(header.seqindex) + size_t(s) * sizeof(gb::mdl::SequenceDesc) +
                      offsetof(gb::mdl::SequenceDesc, numframes);
    const int32_t frames = 65536;
    std::memcpy(mdl.data() + at, &frames, 4);
  }
  const CaseDirs dirs = case_dirs("names/hc_amp");
  const fs::path input = dirs.in / "hc_amp.mdl";
  write_bytes(input, mdl);
  expect_info_and_convert_fail("hc_amp", input, "hc_amp.glb", Position::kNone, dirs.out);
  const RunResult run = run_cli("info " + quoted(input.string()));
  EXPECT_NE(run.output.find("hc_amp.mdl: 43712512 bone poses"), std::string::npos) << run.output;
  EXPECT_EQ(run.output.find("headcrab.mdl"), std::string::npos) << run.output;
}

TEST(MalformedNames, WriteErrorsSayWhy) {
  const CaseDirs dirs = case_dirs("names/write_error");
  const std::string qc = quoted((source_dir() / "fixtures/crate/crate.qc").string());
  // A file size limit of 4 KiB with SIGXFSZ ignored: the write fails with EFBIG, as a full
  // disk fails with ENOSPC, and the message must carry the system's reason.
  const RunResult run =
      run_shell("trap '' XFSZ; ulimit -f 4; " + quoted(cli_path().string()) + " compile " + qc +
                " -q -o " + quoted((dirs.out / "crate.mdl").string()));
  EXPECT_EQ(run.exit_code, 1) << run.output;
  EXPECT_NE(run.output.find("crate.mdl: write error: File too large"), std::string::npos)
      << run.output;
  for (const auto& entry : fs::directory_iterator(dirs.out))
    ADD_FAILURE() << "left behind: " << entry.path();
}

int32_t field(const std::string& mdl, size_t offset) {
  int32_t value;
  std::memcpy(&value, mdl.data() + offset, 4);
  return value;
}

void put_name(std::string& mdl, size_t at, size_t size, const std::string& name) {
  std::memset(mdl.data() + at, 0, size);
  std::memcpy(mdl.data() + at, name.data(), std::min(size, name.size()));
}

// The crate with `patch` applied, decompiled and compiled again: both must succeed, the
// decompile must report a renaming, and the recompiled model's info must show `expected`.
void expect_round_trip(const std::string& label, const std::function<void(std::string&)>& patch,
                       const std::string& expected) {
  SCOPED_TRACE(label);
  ASSERT_FALSE(crate_mdl().empty());
  std::string mdl = crate_mdl();
  patch(mdl);
  const fs::path dir = scratch_dir("malformed/names/" + label);
  write_bytes(dir / "crate.mdl", mdl);
  const RunResult decompiled = run_cli("decompile " + quoted((dir / "crate.mdl").string()) + " " +
                                       quoted((dir / "src").string()));
  ASSERT_EQ(decompiled.exit_code, 0) << decompiled.output;
  EXPECT_NE(decompiled.output.find("crate.mdl: renamed"), std::string::npos) << decompiled.output;
  const RunResult compiled = run_cli("compile " + quoted((dir / "src/crate.qc").string()) +
                                     " -q -o " + quoted((dir / "again.mdl").string()));
  ASSERT_EQ(compiled.exit_code, 0) << decompiled.output << compiled.output;
  const RunResult info = run_cli("info " + quoted((dir / "again.mdl").string()) + " --json");
  EXPECT_NE(info.output.find(expected), std::string::npos) << info.output;
  // The same through convert --to qc.
  const RunResult converted = run_cli("convert " + quoted((dir / "crate.mdl").string()) + " " +
                                      quoted((dir / "qc").string()) + " --to qc");
  ASSERT_EQ(converted.exit_code, 0) << converted.output;
  EXPECT_NE(converted.output.find("renamed"), std::string::npos) << converted.output;
  const RunResult again = run_cli("compile " + quoted((dir / "qc/crate.qc").string()) + " -q -o " +
                                  quoted((dir / "again2.mdl").string()));
  EXPECT_EQ(again.exit_code, 0) << again.output;
}

constexpr size_t kSeqIndex = offsetof(gb::mdl::Header, seqindex);
constexpr size_t kBoneIndex = offsetof(gb::mdl::Header, boneindex);
constexpr size_t kTextureIndex = offsetof(gb::mdl::Header, textureindex);

TEST(MalformedNames, EmptySequenceNameCompilesBack) {
  expect_round_trip(
      "empty_sequence",
      [](std::string& mdl) { put_name(mdl, size_t(field(mdl, kSeqIndex)), 32, ""); }, "sequence");
}

TEST(MalformedNames, SequenceLabelsWithoutNulCompileBack) {
  expect_round_trip(
      "long_sequence",
      [](std::string& mdl) {
        const auto seq = size_t(field(mdl, kSeqIndex));
        put_name(mdl, seq, 32, std::string(32, 'w'));
        // The second sequence already holds what the first one's cut would be: both stay apart.
        if (field(mdl, offsetof(gb::mdl::Header, numseq)) > 1)
          put_name(mdl, seq + sizeof(gb::mdl::SequenceDesc), 32, std::string(31, 'w'));
      },
      std::string(29, 'w') + "_2");
}

TEST(MalformedNames, TextureNameWithoutNulCompilesBack) {
  expect_round_trip(
      "long_texture",
      [](std::string& mdl) {
        put_name(mdl, size_t(field(mdl, kTextureIndex)), 64, std::string(64, 'T'));
      },
      std::string(59, 'T') + ".bmp");
}

TEST(MalformedNames, BoneNameWithAQuoteCompilesBack) {
  expect_round_trip(
      "quoted_bone",
      [](std::string& mdl) {
        const auto bone = size_t(field(mdl, kBoneIndex));
        put_name(mdl, bone, 32, "lid\"hinge\x01");
      },
      "lid_hinge_");
}

} // namespace

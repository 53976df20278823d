// Damaged copies of the crate's reference SMD through `info`, `convert x.smd out/x.glb` and
// `compile` of the crate's QC pointing at it: each must fail with "x.smd:LINE", status 1 and
// nothing written.
#include "core/files.h"
#include "tests/malformed/malformed_support.h"
#include "tests/support/test_support.h"

#include <gtest/gtest.h>

namespace {

namespace fs = std::filesystem;
using namespace gb::test;

std::string crate_file(const std::string& name) {
  return gb::read_file(source_dir() / "fixtures/crate" / name);
}

// `text` with its first occurrence of `from` replaced (the case fails if there is none).
std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

// `text` up to (not including) the first occurrence of `marker`, plus `tail`.
std::string cut_before(const std::string& text, const std::string& marker,
                       const std::string& tail) {
  const size_t at = text.find(marker);
  EXPECT_NE(at, std::string::npos) << marker;
  return text.substr(0, at) + tail;
}

void expect_smd_fails(const std::string& label, const std::string& smd) {
  const CaseDirs dirs = case_dirs("smd/" + label);
  const fs::path input = dirs.in / (label + ".smd");
  write_bytes(input, smd);
  expect_info_and_convert_fail(label, input, label + ".glb", Position::kLine, dirs.out);
  // The crate's QC with this SMD as its body.
  for (const char* name : {"crate.bmp", "crate_idle.smd", "crate_open.smd"})
    write_bytes(dirs.in / name, crate_file(name));
  write_bytes(dirs.in / "crate.qc",
              replaced(crate_file("crate.qc"), "\"crate_ref\"", "\"" + label + "\""));
  expect_clean_failure({label + " compile",
                        "compile " + quoted((dirs.in / "crate.qc").string()) + " -q -o " +
                            quoted((dirs.out / "crate.mdl").string()),
                        input.string(), Position::kLine, dirs.out});
}

const char* const kFirstVertex = "0 -16.000000 -16.000000 28.000000 0 0 1 0.000000 0.000000";
const char* const kRootPose = "0 0.000000 0.000000 0.000000 0.000000 0.000000 0.000000";

TEST(MalformedSmd, TriangleNamesBoneThatDoesNotExist) {
  expect_smd_fails("bone_9", replaced(crate_file("crate_ref.smd"), kFirstVertex,
                                      "9 -16.000000 -16.000000 28.000000 0 0 1 0 0"));
  expect_smd_fails("bone_minus_1", replaced(crate_file("crate_ref.smd"), kFirstVertex,
                                            "-1 -16.000000 -16.000000 28.000000 0 0 1 0 0"));
  expect_smd_fails("bone_huge", replaced(crate_file("crate_ref.smd"), kFirstVertex,
                                         "99999999999 -16 -16 28 0 0 1 0 0"));
}

TEST(MalformedSmd, NanAndInfinity) {
  const std::string ref = crate_file("crate_ref.smd");
  expect_smd_fails("nan_pose", replaced(ref, kRootPose, "0 nan 0 0 0 0 0"));
  expect_smd_fails("inf_rotation", replaced(ref, kRootPose, "0 0 0 0 0 -inf 0"));
  expect_smd_fails("inf_vertex", replaced(ref, kFirstVertex, "0 inf -16 28 0 0 1 0 0"));
  expect_smd_fails("nan_normal", replaced(ref, kFirstVertex, "0 -16 -16 28 NaN 0 1 0 0"));
  expect_smd_fails("nan_uv", replaced(ref, kFirstVertex, "0 -16 -16 28 0 0 1 0 nan"));
  expect_smd_fails("overflow_vertex", replaced(ref, kFirstVertex, "0 1e999 -16 28 0 0 1 0 0"));
}

TEST(MalformedSmd, BoneParentCycles) {
  const std::string ref = crate_file("crate_ref.smd");
  expect_smd_fails("parent_cycle",
                   replaced(replaced(ref, "0 \"crate_root\" -1", "0 \"crate_root\" 1"),
                            "1 \"lid\" 0", "1 \"lid\" 0"));
  expect_smd_fails("parent_self", replaced(ref, "1 \"lid\" 0", "1 \"lid\" 1"));
  expect_smd_fails("parent_missing", replaced(ref, "1 \"lid\" 0", "1 \"lid\" 7"));
}

TEST(MalformedSmd, TruncatedAtEverySection) {
  const std::string ref = crate_file("crate_ref.smd");
  expect_smd_fails("trunc_nodes", cut_before(ref, "1 \"lid\"", ""));
  expect_smd_fails("trunc_skeleton", cut_before(ref, "time 0", "time 0\n"));
  expect_smd_fails("trunc_triangles", cut_before(ref, "triangles", "triangles\ncrate.bmp\n"));
  expect_smd_fails("trunc_triangle", ref.substr(0, ref.find(kFirstVertex) + 60));
  expect_smd_fails("no_version", "nodes\n0 \"a\" -1\nend\n");
}

} // namespace

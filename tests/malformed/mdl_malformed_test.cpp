// Damaged copies of the crate's compiled .mdl (compiled here from fixtures/crate) through
// `info` and `convert x.mdl out/x.glb`: each must fail with "x.mdl: byte N", status 1 and
// nothing written.
#include "core/files.h"
#include "tests/malformed/malformed_support.h"
#include "tests/malformed/mdl_damage.h"
#include "tests/support/test_support.h"

#include <gtest/gtest.h>

namespace {

namespace fs = std::filesystem;
using namespace gb::test;

void expect_each_fails(const std::string& group, const std::vector<DamagedFile>& files) {
  ASSERT_FALSE(files.empty());
  for (const DamagedFile& damaged : files) {
    const CaseDirs dirs = case_dirs(group + "/" + damaged.label);
    const fs::path input = dirs.in / (damaged.label + ".mdl");
    write_bytes(input, damaged.bytes);
    const Position position = damaged.bytes.empty() ? Position::kNone : Position::kByte;
    expect_info_and_convert_fail(damaged.label, input, damaged.label + ".glb", position, dirs.out);
  }
}

class MalformedMdl : public ::testing::Test {
protected:
  void SetUp() override {
    if (crate_mdl().empty()) GTEST_FAIL() << "the crate did not compile";
  }
};

TEST_F(MalformedMdl, TruncatedAtEverySectionBoundary) {
  expect_each_fails("mdl_trunc", truncated_at_sections(crate_mdl()));
}
TEST_F(MalformedMdl, CountsTimes1000) {
  expect_each_fails("mdl_x1000", counts_times_1000(crate_mdl()));
}
TEST_F(MalformedMdl, OffsetsPastTheEnd) {
  expect_each_fails("mdl_past_end", offsets_past_end(crate_mdl()));
}
TEST_F(MalformedMdl, NegativeSizes) {
  expect_each_fails("mdl_negative", negative_sizes(crate_mdl()));
}
TEST_F(MalformedMdl, NanAndInfinity) {
  expect_each_fails("mdl_non_finite", non_finite_floats(crate_mdl()));
}
TEST_F(MalformedMdl, BoneParentCycles) {
  expect_each_fails("mdl_parents", bone_parent_cycles(crate_mdl()));
}

} // namespace

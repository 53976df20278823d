// Regression (issue #7 malformed suite): "nan" and "inf" are numbers to std::from_chars, but
// never a position, angle, normal or texture coordinate; each is refused at its column.
#include "tests/smd/smd_test_helpers.h"

#include <gtest/gtest.h>

namespace gb {
namespace {

using test::expect_smd_error;

// Lines 6-7 (`pose`: time and bone line) and line 11 (`vertex`: the first vertex) are given.
std::string smd_with(const std::string& pose, const std::string& vertex) {
  return "version 1\nnodes\n0 \"a\" -1\nend\nskeleton\n" + pose + "\nend\ntriangles\nskin.bmp\n" +
         vertex + "\n0 1 0 0 0 0 1 1 0\n0 1 1 0 0 0 1 1 1\nend\n";
}
const char* const kPose = "time 0\n0 0 0 0 0 0 0";
const char* const kVertex = "0 0 0 0 0 0 1 0 0";

TEST(SmdNonFinite, NanAndInfinityAreRefusedWhereTheyStand) {
  expect_smd_error(smd_with("time 0\n0 nan 0 0 0 0 0", kVertex), 7, 3, "not a finite number");
  expect_smd_error(smd_with("time 0\n0 0 0 0 0 -inf 0", kVertex), 7, 11, "'-inf'");
  expect_smd_error(smd_with(kPose, "0 INF 0 0 0 0 1 0 0"), 11, 3, "not a finite number");
  expect_smd_error(smd_with(kPose, "0 0 0 0 NaN 0 1 0 0"), 11, 9, "not a finite number");
  expect_smd_error(smd_with(kPose, "0 0 0 0 0 0 1 0 nan"), 11, 17, "not a finite number");
}

TEST(SmdNonFinite, FiniteValuesStillParse) {
  EXPECT_NO_THROW(parse_smd(smd_with(kPose, "0 1e30 -2.5e-3 0 0 0 1 0 0"), "t.smd"));
}

} // namespace
} // namespace gb

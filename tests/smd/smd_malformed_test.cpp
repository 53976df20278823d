// Malformed SMDs: each must fail with gb::Error at the right line and column, saying what was
// expected. Columns are 1-based byte positions within the line.
#include "tests/smd/smd_test_helpers.h"

#include <gtest/gtest.h>

namespace gb {
namespace {

using test::expect_smd_error;

// Lines: 1 version, 2 nodes, 3-5 bones, 6 end, 7 skeleton, 8 time 0, 9-11 poses, 12 end,
// 13 triangles, 14 texture, 15-17 vertices, 18 end.
const std::string kGood = "version 1\n"
                          "nodes\n"
                          "0 \"a\" -1\n"
                          "1 \"b\" 0\n"
                          "2 \"c\" 1\n"
                          "end\n"
                          "skeleton\n"
                          "time 0\n"
                          "0 1 2 3 0.1 0.2 0.3\n"
                          "1 0 0 0 0 0 0\n"
                          "2 0 0 0 0 0 0\n"
                          "end\n"
                          "triangles\n"
                          "skin.bmp\n"
                          "0 0 0 0 0 0 1 0 0\n"
                          "1 1 0 0 0 0 1 1 0\n"
                          "2 1 1 0 0 0 1 1 1\n"
                          "end\n";

std::string with(const std::string& from, const std::string& to) {
  std::string text = kGood;
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

std::string up_to(const std::string& through) {
  return kGood.substr(0, kGood.find(through) + through.size());
}

TEST(SmdMalformed, TheBaseFileIsGood) {
  EXPECT_NO_THROW(parse_smd(kGood, "t.smd"));
}

TEST(SmdMalformed, Version) {
  expect_smd_error(with("version 1", "version 2"), 1, 9, "unsupported SMD version 2 (expected 1)");
  expect_smd_error(with("version 1", "version"), 1, 8, "expected the version number");
  expect_smd_error(with("version 1\n", ""), 1, 1, "expected 'version 1', found 'nodes'");
  expect_smd_error("", 1, 1, "empty file");
  expect_smd_error("\n\n", 3, 1, "empty file");
}

TEST(SmdMalformed, Nodes) {
  expect_smd_error(with("0 \"a\" -1", "0 \"a\" 1"), 3, 7, "parents must precede children");
  expect_smd_error(with("2 \"c\" 1", "2 \"c\" 2"), 5, 7, "parents must precede children");
  expect_smd_error(with("1 \"b\" 0", "1 \"b\" -3"), 4, 7, "neither -1");
  expect_smd_error(with("2 \"c\" 1", "3 \"c\" 1"), 5, 1, "expected bone index 2, found 3");
  expect_smd_error(with("0 \"a\" -1", "0 \"a -1"), 3, 3, "closing '\"'");
  expect_smd_error(with("1 \"b\" 0", "1 \"b\""), 4, 6, "expected the parent bone index");
  expect_smd_error(with("version 1\n", "version 1\ntriangles\nend\n"), 2, 1,
                   "expected a 'nodes' block before");
  expect_smd_error("version 1\n", 2, 1, "expected a 'nodes' block, found the end of the file");
  expect_smd_error(kGood + "nodes\nend\n", 19, 1, "second 'nodes' block");
  expect_smd_error(with("nodes\n", "nodes extra\n"), 2, 7, "unexpected 'extra' after nodes");
}

TEST(SmdMalformed, Skeleton) {
  expect_smd_error(with("0 1 2 3 0.1", "7 1 2 3 0.1"), 9, 1, "bone index 7 is not in the nodes");
  expect_smd_error(with("0 1 2 3 0.1", "0 1 2 x 0.1"), 9, 7, "expected the position z, found 'x'");
  expect_smd_error(with("0.2 0.3\n", "0.2\n"), 9, 16,
                   "expected the rotation z (radians), found "
                   "the end of the line");
  expect_smd_error(with("0.2 0.3\n", "0.2 0.3 9\n"), 9, 21, "unexpected '9' after the rotation z");
  expect_smd_error(with("time 0\n", ""), 8, 1, "expected 'time <frame>' before the first pose");
  expect_smd_error(with("time 0\n", "time 1.5\n"), 8, 6, "expected a frame number after 'time'");
  expect_smd_error(with("2 0 0 0 0 0 0\nend\n", "2 0 0 0 0 0 0\ntime 200000\nend\n"), 12, 1,
                   "span more than 100000 frames");
}

TEST(SmdMalformed, Triangles) {
  expect_smd_error(with("2 1 1 0 0 0 1 1 1", "3 1 1 0 0 0 1 1 1"), 17, 1,
                   "bone index 3 is not in the nodes block (0..2)");
  expect_smd_error(with("0 0 0 0 0 0 1 0 0", "0 0 0 0 0 0 1 0 0 1 5 1.0"), 15, 21,
                   "bone index 5 is not in the nodes block");
  expect_smd_error(with("0 0 0 0 0 0 1 0 0", "0 0 0 0 0 0 1 0 0 2 1 0.5"), 15, 26,
                   "expected the bone index of a weight link, found the end of the line");
  expect_smd_error(with("0 0 0 0 0 0 1 0 0", "0 0 0 0 0 0 1 0 0 1 1 0.5 7"), 15, 27,
                   "unexpected '7' after the weight links");
  expect_smd_error(with("0 0 0 0 0 0 1 0 0", "0 0 0 0 0 0 1 0 0 -1"), 15, 19,
                   "negative weight link count -1");
  expect_smd_error(with("0 0 0 0 0 0 1 0 0", "0 0 0 0 0 0 1 0 0 1000000000 0 1"), 15, 33,
                   "expected the bone index of a weight link, found the end of the line");
  expect_smd_error(with("0 0 0 0 0 0 1 0 0", "0 0 0 0 0 0 1 0 0 x"), 15, 19,
                   "expected the weight link count");
  expect_smd_error(with("1 1 0 0 0 0 1 1 0", "1 1 0 0 0 0 1"), 16, 14,
                   "expected the texture coordinate u, found the end of the line");
  expect_smd_error(with("2 1 1 0 0 0 1 1 1\n", "2 1 1 0 0 0 1 1 1\n2 1 1 0 0 0 1 1 1\n"), 18, 1,
                   "expected a texture name, found a vertex line");
  expect_smd_error(with("end\ntriangles\nskin.bmp\n", "end\ntriangles\nskin.bmp\nend\n"), 15, 1,
                   "expected the first vertex line of the triangle, found 'end'");
  expect_smd_error(kGood + "bogus\n", 19, 1, "expected 'nodes', 'skeleton' or 'triangles'");
}

TEST(SmdMalformed, TruncatedFiles) {
  expect_smd_error(up_to("0 \"a\" -1\n"), 4, 1,
                   "expected a bone line or 'end' of the nodes block, found the end of the file");
  expect_smd_error(up_to("0 \"a\" -1"), 3, 9, "found the end of the file");
  expect_smd_error(up_to("skeleton\n"), 8, 1,
                   "expected 'time', a bone pose or 'end' of the skeleton block, found the end");
  expect_smd_error(up_to("0 1 2 3 0.1 0.2 0.3\n"), 10, 1, "'end' of the skeleton block");
  expect_smd_error(up_to("triangles\n"), 14, 1,
                   "expected a texture name or 'end' of the "
                   "triangles block, found the end of the file");
  expect_smd_error(up_to("skin.bmp\n"), 15, 1,
                   "expected the first vertex line of the triangle, found the end of the file");
  expect_smd_error(up_to("1 1 0 0 0 0 1 1 0\n"), 17, 1,
                   "expected the third vertex line of the triangle, found the end of the file");
  expect_smd_error(up_to("2 1 1 0 0 0 1 1"), 17, 16,
                   "expected the texture coordinate v, found the end of the line");
  expect_smd_error(up_to("2 1 1 0 0 0 1 1 1\n"), 18, 1, "'end' of the triangles block");
}

} // namespace
} // namespace gb

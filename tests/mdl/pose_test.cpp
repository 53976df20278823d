// Posing and triangle decoding on a hand-made two-bone model; expected numbers worked out by
// hand from R = Rz * Ry * Rx (coordinates.md §3).
#include "core/error.h"
#include "formats/mdl/anim_decode.h"
#include "formats/mdl/pose.h"
#include "formats/mdl/triangle_commands.h"

#include <gtest/gtest.h>

#include <numbers>

namespace {

using namespace gb;

compiled::Model two_bones() {
  compiled::Model model;
  model.name = "hand";
  compiled::Bone root;
  root.name = "root";
  root.value = {1, 2, 3, 0, 0, float(std::numbers::pi / 2)}; // turned 90 degrees about Z
  root.scale = {0.5f, 0.5f, 0.5f, 0.001f, 0.001f, 0.001f};
  compiled::Bone child;
  child.name = "child";
  child.parent = 0;
  child.value = {1, 0, 0, 0, 0, 0};
  model.bones = {root, child};
  compiled::Sequence seq;
  seq.name = "move";
  seq.frame_count = 2;
  seq.blends.assign(1, std::vector<compiled::BoneAnimation>(2));
  seq.blends[0][0].channels[0] = {mdl::anim_header(2, 2), 100, 200}; // root x += 50, 100
  model.sequences.push_back(seq);
  return model;
}

void expect_near(const glm::vec3& a, const glm::vec3& b) {
  EXPECT_NEAR(a.x, b.x, 1e-5);
  EXPECT_NEAR(a.y, b.y, 1e-5);
  EXPECT_NEAR(a.z, b.z, 1e-5);
}

TEST(Pose, DefaultPoseChainsParentTimesLocal) {
  const compiled::Model model = two_bones();
  const auto matrices = mdl::bone_matrices(model, mdl::default_pose(model));
  // Child at root + Rz(90) * (1, 0, 0) = (1, 2, 3) + (0, 1, 0).
  expect_near(glm::vec3(matrices[1][3]), glm::vec3(1, 3, 3));
  compiled::SubModel sub;
  sub.vertices = {glm::vec3(0, 0, 1), glm::vec3(1, 0, 0)};
  sub.vertex_bones = {1, 1};
  sub.normals = {glm::vec3(1, 0, 0)};
  sub.normal_bones = {0};
  const auto posed = mdl::posed_vertices(sub, matrices);
  expect_near(posed[0], glm::vec3(1, 3, 4));
  expect_near(posed[1], glm::vec3(1, 4, 3));
  expect_near(mdl::posed_normals(sub, matrices)[0], glm::vec3(0, 1, 0)); // rotation only
  sub.vertex_bones = {1, 2};
  EXPECT_THROW(mdl::posed_vertices(sub, matrices), Error);
}

TEST(Pose, SequenceValuesAreDefaultPlusStoredTimesScale) {
  const compiled::Model model = two_bones();
  EXPECT_FLOAT_EQ(mdl::sequence_pose(model, 0, 0, 0)[0].position.x, 1 + 50);
  EXPECT_FLOAT_EQ(mdl::sequence_pose(model, 0, 0, 1)[0].position.x, 1 + 100);
  EXPECT_FLOAT_EQ(mdl::sequence_pose(model, 0, 0, 1)[0].position.y, 2); // no stream: default
  const auto frames = mdl::sequence_frames(model, 0, 0);
  ASSERT_EQ(frames.size(), 4u);
  EXPECT_FLOAT_EQ(frames[2].position.x, 101);        // frame 1, bone 0
  EXPECT_EQ(frames[3], mdl::default_pose(model)[1]); // frame 1, bone 1
  EXPECT_THROW(mdl::sequence_pose(model, 1, 0, 0), Error);
  EXPECT_THROW(mdl::sequence_pose(model, 0, 1, 0), Error);
  EXPECT_THROW(mdl::sequence_pose(model, 0, 0, 2), Error); // stream covers 2 frames
}

TEST(Pose, ParentThatDoesNotPrecedeIsRefused) {
  compiled::Model model = two_bones();
  model.bones[0].parent = 1;
  EXPECT_THROW(mdl::bone_matrices(model, mdl::default_pose(model)), Error);
  model.bones[0].parent = 0;
  EXPECT_THROW(mdl::bone_matrices(model, mdl::default_pose(model)), Error);
}

compiled::TriangleCommand command(bool fan, int corners) {
  compiled::TriangleCommand c;
  c.fan = fan;
  for (int i = 0; i < corners; ++i) c.corners.push_back({int16_t(i), 0, 0, 0});
  return c;
}

std::vector<std::array<int, 3>> indices(const std::vector<mdl::CommandTriangle>& tris) {
  std::vector<std::array<int, 3>> out;
  for (const auto& t : tris) out.push_back({t[0].vertex, t[1].vertex, t[2].vertex});
  return out;
}

TEST(TriangleCommands, StripAlternatesAndFanPivotsOnTheFirstCorner) {
  using T = std::vector<std::array<int, 3>>;
  EXPECT_EQ(indices(mdl::command_triangles(command(false, 5))),
            (T{{0, 1, 2}, {2, 1, 3}, {2, 3, 4}}));
  EXPECT_EQ(indices(mdl::command_triangles(command(true, 4))), (T{{0, 1, 2}, {0, 2, 3}}));
  EXPECT_TRUE(mdl::command_triangles(command(false, 2)).empty());
  compiled::Mesh mesh;
  mesh.commands = {command(false, 3), command(true, 4)};
  EXPECT_EQ(mdl::mesh_triangles(mesh).size(), 3u);
}

} // namespace

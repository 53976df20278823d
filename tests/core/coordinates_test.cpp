// Axes/units conversion between the SMD frame (Z up, faces -Y, inches) and glTF (Y up, faces
// +Z, metres). Expected values come from coordinates.md §5: SMD -> glTF (x, y, z) -> (x, z, -y)*s.
#include "core/coordinates.h"
#include "core/error.h"
#include "core/math.h"

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

namespace {

constexpr float kPi = 3.14159265358979f;
const gb::CoordinateSystem kHl{gb::UpAxis::Z, 0.0254};
const gb::CoordinateSystem kGltf{gb::UpAxis::Y, 1.0};

void expect_near(const glm::vec3& a, const glm::vec3& b, float tolerance) {
  EXPECT_NEAR(a.x, b.x, tolerance);
  EXPECT_NEAR(a.y, b.y, tolerance);
  EXPECT_NEAR(a.z, b.z, tolerance);
}

void expect_near(const glm::mat4& a, const glm::mat4& b, float tolerance) {
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) EXPECT_NEAR(a[c][r], b[c][r], tolerance) << c << "," << r;
}

gb::Vertex vertex(glm::vec3 position, glm::vec3 normal, int bone) {
  gb::Vertex v;
  v.position = position;
  v.normal = normal;
  v.bone = bone;
  return v;
}

// Three bones (root, child, grandchild) with rotations about all axes, one triangle, one
// two-frame animation and game data: the shape of a small character in the SMD frame.
gb::Scene small_character() {
  gb::Scene scene;
  scene.coordinates = kHl;
  scene.bones = {{"root", -1, {{1, 2, 3}, {0.3f, -0.2f, 0.9f}}, false},
                 {"spine", 0, {{0, 0, 20}, {-0.4f, 0.7f, 0.1f}}, false},
                 {"head", 1, {{5, -3, 12}, {1.1f, 0.25f, -2.0f}}, false}};
  gb::Mesh mesh;
  mesh.name = "body";
  gb::Triangle t;
  t.corners = {vertex({0, -10, 50}, {0, -1, 0}, 2), vertex({5, -8, 40}, {0.6f, -0.8f, 0}, 1),
               vertex({-5, -8, 40}, {-0.6f, -0.8f, 0}, 1)};
  mesh.triangles.push_back(t);
  for (const gb::Bone& b : scene.bones) mesh.bind_pose.push_back(b.rest);
  scene.meshes.push_back(mesh);
  gb::Animation anim;
  anim.name = "idle";
  anim.bone_count = 3;
  anim.bone_present = {1, 1, 1};
  anim.poses = {{{1, 2, 3}, {0.3f, -0.2f, 0.9f}}, {{0, 0, 20}, {0.2f, 0.1f, 0}},
                {{5, -3, 12}, {0, 0, 1.0f}},      {{2, 4, 3}, {0.1f, 0.5f, -1.2f}},
                {{0, 1, 20}, {0, 0, 0}},          {{5, -3, 12}, {-0.5f, 0.3f, 0.2f}}};
  scene.animations.push_back(anim);
  scene.game.attachments.push_back({"muzzle", "head", {0, -6, 2}});
  scene.game.hitboxes.push_back({1, "head", {-4, -5, -1}, {4, 3, 9}});
  scene.game.eye_position = {0, -4, 64};
  scene.game.bbox_min = {-16, -16, 0};
  scene.game.bbox_max = {16, 16, 72};
  gb::Sequence sequence;
  sequence.origin = {1, 2, 3};
  sequence.linear_movement = {40, 0, 0};
  scene.game.sequences.push_back(sequence);
  return scene;
}

glm::mat3 smd_to_gltf_rows() {
  // Rows of the basis change written out from the table: X = x, Y = z, Z = -y.
  glm::mat3 m(0.0f);
  m[0][0] = 1;  // row 0 col 0
  m[2][1] = 1;  // row 1 col 2
  m[1][2] = -1; // row 2 col 1
  return m;
}

TEST(Coordinates, KnownPointMapsAsTheTableSays) {
  gb::Scene scene = small_character();
  gb::convert_coordinates(scene, kGltf);
  const gb::Vertex& v = scene.meshes[0].triangles[0].corners[0];
  expect_near(v.position, glm::vec3(0, 50, 10) * 0.0254f, 1e-6f); // (0,-10,50) -> (0,50,10)*s
  expect_near(v.normal, {0, 0, 1}, 0);                            // normals are not scaled
  expect_near(scene.bones[0].rest.position, glm::vec3(1, 3, -2) * 0.0254f, 1e-6f);
  EXPECT_EQ(scene.coordinates.up, gb::UpAxis::Y);
  EXPECT_EQ(scene.coordinates.metres_per_unit, 1.0);
}

TEST(Coordinates, BasisChangeIsAProperRotationAndItsInverse) {
  glm::mat3 to_gltf = gb::basis_change(gb::UpAxis::Z, gb::UpAxis::Y);
  glm::mat3 to_hl = gb::basis_change(gb::UpAxis::Y, gb::UpAxis::Z);
  EXPECT_EQ(to_gltf, smd_to_gltf_rows());
  EXPECT_FLOAT_EQ(glm::determinant(to_gltf), 1.0f);
  EXPECT_EQ(to_hl * to_gltf, glm::mat3(1.0f));
  EXPECT_EQ(gb::basis_change(gb::UpAxis::Y, gb::UpAxis::Y), glm::mat3(1.0f));
  expect_near(to_hl * glm::vec3(1, 2, 3), {1, -3, 2}, 0); // glTF -> SMD: (X, -Z, Y)
}

TEST(Coordinates, RotationsAreConjugated) {
  gb::Scene before = small_character();
  gb::Scene after = before;
  gb::convert_coordinates(after, kGltf);
  glm::mat3 p = smd_to_gltf_rows();
  for (size_t i = 0; i < before.bones.size(); ++i) {
    glm::mat3 expected = p * gb::euler_to_matrix(before.bones[i].rest.rotation) * glm::transpose(p);
    glm::mat3 got = gb::euler_to_matrix(after.bones[i].rest.rotation);
    for (int c = 0; c < 3; ++c)
      for (int r = 0; r < 3; ++r) EXPECT_NEAR(got[c][r], expected[c][r], 1e-6f);
  }
  // The quaternion rule of the table: (qx, qy, qz, qw) -> (qx, qz, -qy, qw), up to sign.
  glm::quat q = gb::euler_to_quat(before.bones[2].rest.rotation);
  glm::quat r = gb::euler_to_quat(after.bones[2].rest.rotation);
  float sign = r.w * q.w < 0 ? -1.0f : 1.0f;
  EXPECT_NEAR(sign * r.x, q.x, 1e-6f);
  EXPECT_NEAR(sign * r.y, q.z, 1e-6f);
  EXPECT_NEAR(sign * r.z, -q.y, 1e-6f);
  EXPECT_NEAR(sign * r.w, q.w, 1e-6f);
}

TEST(Coordinates, YawAboutSmdZBecomesYawAboutGltfY) {
  gb::Scene scene;
  scene.bones = {{"root", -1, {{0, 0, 0}, {0, 0, kPi / 6}}, false}};
  gb::convert_coordinates(scene, kGltf);
  expect_near(scene.bones[0].rest.rotation, {0, kPi / 6, 0}, 1e-6f);
}

TEST(Coordinates, RoundTripRestoresEverything) {
  const gb::Scene original = small_character();
  gb::Scene scene = original;
  gb::convert_coordinates(scene, kGltf);
  gb::convert_coordinates(scene, kHl);
  EXPECT_EQ(scene.coordinates.up, gb::UpAxis::Z);
  EXPECT_EQ(scene.coordinates.metres_per_unit, 0.0254);
  for (size_t i = 0; i < original.bones.size(); ++i) {
    expect_near(scene.bones[i].rest.position, original.bones[i].rest.position, 1e-5f);
    expect_near(scene.bones[i].rest.rotation, original.bones[i].rest.rotation, 1e-5f);
    expect_near(scene.meshes[0].bind_pose[i].rotation, original.meshes[0].bind_pose[i].rotation,
                1e-5f);
  }
  for (int k = 0; k < 3; ++k) {
    expect_near(scene.meshes[0].triangles[0].corners[size_t(k)].position,
                original.meshes[0].triangles[0].corners[size_t(k)].position, 1e-5f);
    expect_near(scene.meshes[0].triangles[0].corners[size_t(k)].normal,
                original.meshes[0].triangles[0].corners[size_t(k)].normal, 1e-6f);
  }
  for (size_t i = 0; i < original.animations[0].poses.size(); ++i) {
    expect_near(scene.animations[0].poses[i].position, original.animations[0].poses[i].position,
                1e-5f);
    expect_near(scene.animations[0].poses[i].rotation, original.animations[0].poses[i].rotation,
                1e-5f);
  }
  expect_near(scene.game.attachments[0].origin, original.game.attachments[0].origin, 1e-5f);
  expect_near(scene.game.hitboxes[0].min, original.game.hitboxes[0].min, 1e-5f);
  expect_near(scene.game.hitboxes[0].max, original.game.hitboxes[0].max, 1e-5f);
  expect_near(scene.game.eye_position, original.game.eye_position, 1e-5f);
  expect_near(scene.game.bbox_max, original.game.bbox_max, 1e-5f);
  expect_near(scene.game.sequences[0].origin, original.game.sequences[0].origin, 1e-5f);
}

// The hierarchy composes in the new frame: each converted world matrix is B * W * B^-1 with
// its translation scaled, for the rest pose and for every animation frame.
TEST(Coordinates, WorldMatricesTransformConsistently) {
  const gb::Scene before = small_character();
  gb::Scene after = before;
  gb::convert_coordinates(after, kGltf);
  glm::mat4 b(smd_to_gltf_rows());
  const float s = 0.0254f;
  auto expected_world = [&](const glm::mat4& w) {
    glm::mat4 out = b * w * glm::transpose(b);
    out[3] = glm::vec4(glm::vec3(out[3]) * s, 1.0f);
    return out;
  };
  std::vector<glm::mat4> w0 = gb::rest_world_matrices(before.bones);
  std::vector<glm::mat4> w1 = gb::rest_world_matrices(after.bones);
  for (size_t i = 0; i < w0.size(); ++i) {
    expect_near(w1[i], expected_world(w0[i]), 1e-5f);
    // World position of a bone after == converted world position before.
    expect_near(glm::vec3(w1[i][3]), smd_to_gltf_rows() * glm::vec3(w0[i][3]) * s, 1e-5f);
  }
  const gb::Animation& a0 = before.animations[0];
  const gb::Animation& a1 = after.animations[0];
  for (int f = 0; f < a0.frame_count(); ++f) {
    std::vector<gb::BonePose> p0(a0.poses.begin() + f * 3, a0.poses.begin() + f * 3 + 3);
    std::vector<gb::BonePose> p1(a1.poses.begin() + f * 3, a1.poses.begin() + f * 3 + 3);
    std::vector<glm::mat4> m0 = gb::world_matrices(before.bones, p0);
    std::vector<glm::mat4> m1 = gb::world_matrices(after.bones, p1);
    for (size_t i = 0; i < m0.size(); ++i) expect_near(m1[i], expected_world(m0[i]), 1e-5f);
  }
  // A bone-local attachment lands on the converted model-space point.
  glm::vec3 muzzle0 = glm::vec3(w0[2] * glm::vec4(before.game.attachments[0].origin, 1));
  glm::vec3 muzzle1 = glm::vec3(w1[2] * glm::vec4(after.game.attachments[0].origin, 1));
  expect_near(muzzle1, smd_to_gltf_rows() * muzzle0 * s, 1e-5f);
}

TEST(Coordinates, CharacterFacingMinusYEndsFacingPlusZ) {
  gb::Scene scene = small_character();
  gb::convert_coordinates(scene, kGltf);
  const gb::Triangle& t = scene.meshes[0].triangles[0];
  // The nose (front-most vertex, normal -Y in SMD) now points +Z and sits in front (+Z).
  expect_near(t.corners[0].normal, {0, 0, 1}, 0);
  EXPECT_GT(t.corners[0].position.z, 0);
  // Up stays up: the head (z = 50 in SMD) is at y = 50 * s.
  EXPECT_NEAR(t.corners[0].position.y, 50 * 0.0254f, 1e-6f);
  // Winding is unchanged: the face normal still agrees with the vertex normals.
  glm::vec3 face = glm::cross(t.corners[1].position - t.corners[0].position,
                              t.corners[2].position - t.corners[0].position);
  gb::Scene original = small_character();
  const gb::Triangle& o = original.meshes[0].triangles[0];
  glm::vec3 face0 = glm::cross(o.corners[1].position - o.corners[0].position,
                               o.corners[2].position - o.corners[0].position);
  EXPECT_GT(glm::dot(face, t.corners[0].normal) * glm::dot(face0, o.corners[0].normal), 0);
}

TEST(Coordinates, UnitOnlyChangeKeepsAxesAndRotations) {
  const gb::Scene before = small_character();
  gb::Scene after = before;
  gb::convert_coordinates(after, {gb::UpAxis::Z, 1.0});
  EXPECT_EQ(after.coordinates.up, gb::UpAxis::Z);
  for (size_t i = 0; i < before.bones.size(); ++i) {
    EXPECT_EQ(after.bones[i].rest.rotation, before.bones[i].rest.rotation);
    expect_near(after.bones[i].rest.position, before.bones[i].rest.position * 0.0254f, 1e-6f);
  }
  EXPECT_EQ(after.meshes[0].triangles[0].corners[1].normal,
            before.meshes[0].triangles[0].corners[1].normal);
  expect_near(after.game.bbox_max, glm::vec3(16, 16, 72) * 0.0254f, 1e-6f);
  gb::Scene same = before;
  gb::convert_coordinates(same, kHl);
  EXPECT_TRUE(same == before);
}

TEST(Coordinates, GameDataRules) {
  gb::Scene scene = small_character();
  gb::convert_coordinates(scene, kGltf);
  const float s = 0.0254f;
  expect_near(scene.game.attachments[0].origin, glm::vec3(0, 2, 6) * s, 1e-6f);
  // Hitbox (-4,-5,-1)..(4,3,9) -> corners (-4,-1,5) and (4,9,-3): re-sorted per axis.
  expect_near(scene.game.hitboxes[0].min, glm::vec3(-4, -1, -3) * s, 1e-6f);
  expect_near(scene.game.hitboxes[0].max, glm::vec3(4, 9, 5) * s, 1e-6f);
  expect_near(scene.game.eye_position, glm::vec3(0, 64, 4) * s, 1e-6f);
  // Engine-axis boxes keep their axes, only the unit changes.
  expect_near(scene.game.bbox_min, glm::vec3(-16, -16, 0) * s, 1e-6f);
  expect_near(scene.game.bbox_max, glm::vec3(16, 16, 72) * s, 1e-6f);
  expect_near(scene.game.sequences[0].origin, glm::vec3(1, 3, -2) * s, 1e-6f);
  expect_near(scene.game.sequences[0].linear_movement, glm::vec3(40, 0, 0) * s, 1e-6f);
}

TEST(Coordinates, RefusesNonPositiveUnits) {
  gb::Scene scene = small_character();
  EXPECT_THROW(gb::convert_coordinates(scene, {gb::UpAxis::Y, 0.0}), gb::Error);
  EXPECT_THROW(gb::convert_coordinates(scene, {gb::UpAxis::Y, -1.0}), gb::Error);
  EXPECT_THROW(gb::convert_coordinates(scene, {gb::UpAxis::Y, std::nan("")}), gb::Error);
  scene.coordinates.metres_per_unit = 0;
  EXPECT_THROW(gb::convert_coordinates(scene, kGltf), gb::Error);
}

} // namespace

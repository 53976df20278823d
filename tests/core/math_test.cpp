// core/math.h against independent constructions: glm::rotate for R = Rz * Ry * Rx, and
// round trips through matrix_to_euler.
#include "core/math.h"

#include <cmath>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

namespace {

constexpr double kPi = 3.14159265358979323846;

std::vector<glm::vec3> sample_angles() {
  std::vector<glm::vec3> out;
  for (float a = -3.0f; a <= 3.0f; a += 0.7f)
    for (float b = -1.5f; b <= 1.5f; b += 0.5f)
      for (float c = -3.1f; c <= 3.1f; c += 0.9f) out.emplace_back(a, b, c);
  return out;
}

// Rz(c) * Ry(b) * Rx(a) built with glm, not with the formula under test.
glm::mat3 composed(const glm::vec3& e) {
  glm::mat4 m = glm::rotate(glm::mat4(1.0f), e.z, glm::vec3(0, 0, 1)) *
                glm::rotate(glm::mat4(1.0f), e.y, glm::vec3(0, 1, 0)) *
                glm::rotate(glm::mat4(1.0f), e.x, glm::vec3(1, 0, 0));
  return glm::mat3(m);
}

float max_difference(const glm::mat3& a, const glm::mat3& b) {
  float worst = 0;
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) worst = std::max(worst, std::abs(a[c][r] - b[c][r]));
  return worst;
}

TEST(Math, EulerMatrixIsRzRyRx) {
  for (const glm::vec3& e : sample_angles())
    EXPECT_LT(max_difference(gb::euler_to_matrix(e), composed(e)), 1e-6f);
  // Rotating +X by 90 degrees about Z gives +Y (column vectors, fixed axes).
  glm::vec3 y = gb::euler_to_matrix({0, 0, float(kPi / 2)}) * glm::vec3(1, 0, 0);
  EXPECT_NEAR(y.x, 0, 1e-7);
  EXPECT_NEAR(y.y, 1, 1e-7);
}

TEST(Math, EulerQuatAgreesWithEulerMatrix) {
  for (const glm::vec3& e : sample_angles()) {
    glm::quat q = gb::euler_to_quat(e);
    EXPECT_NEAR(glm::length(q), 1.0f, 1e-6f);
    EXPECT_LT(max_difference(glm::mat3_cast(q), gb::euler_to_matrix(e)), 1e-6f);
  }
}

TEST(Math, MatrixToEulerRoundTrip) {
  for (const glm::vec3& e : sample_angles()) {
    glm::vec3 back = gb::matrix_to_euler(gb::euler_to_matrix(e));
    EXPECT_NEAR(back.x, e.x, 1e-5f);
    EXPECT_NEAR(back.y, e.y, 1e-5f);
    EXPECT_NEAR(back.z, e.z, 1e-5f);
    glm::vec3 via_quat = gb::quat_to_euler(gb::euler_to_quat(e));
    EXPECT_LT(max_difference(gb::euler_to_matrix(via_quat), gb::euler_to_matrix(e)), 1e-5f);
  }
}

// At and very near b = +-90 degrees the triple is not unique; the rotation must survive.
TEST(Math, MatrixToEulerAtGimbalLockKeepsTheRotation) {
  for (double offset : {0.0, 1e-7, 1e-2, 0.05})
    for (double sign : {-1.0, 1.0})
      for (float a = -3.0f; a <= 3.0f; a += 0.6f)
        for (float c = -3.0f; c <= 3.0f; c += 0.8f) {
          glm::vec3 e(a, float(sign * (kPi / 2 - offset)), c);
          glm::mat3 m = gb::euler_to_matrix(e);
          glm::vec3 back = gb::matrix_to_euler(m);
          EXPECT_LT(max_difference(gb::euler_to_matrix(back), m), 2e-6f)
              << "a=" << a << " b=" << e.y << " c=" << c;
          EXPECT_LE(std::abs(back.x), float(kPi));
          EXPECT_LE(std::abs(back.z), float(kPi));
        }
}

// Just inside the old |m20| >= 0.999999 threshold, setting c = 0 rebuilt the matrix ~2.8e-3 off.
TEST(Math, MatrixToEulerIsAccurateJustInsideTheGimbalThreshold) {
  for (double offset : {1e-5, 1e-4, 1e-3, 1.4e-3}) {
    glm::vec3 e(0.7f, float(kPi / 2 - offset), -1.9f);
    glm::mat3 m = gb::euler_to_matrix(e);
    EXPECT_LT(max_difference(gb::euler_to_matrix(gb::matrix_to_euler(m)), m), 1e-5f) << offset;
  }
}

TEST(Math, WrapAngleTerminatesOnHugeInput) {
  float w = gb::wrap_angle(1e30f);
  EXPECT_GE(w, -float(kPi));
  EXPECT_LE(w, float(kPi));
}

TEST(Math, WrapAngleIntoMinusPiPi) {
  EXPECT_FLOAT_EQ(gb::wrap_angle(0.0f), 0.0f);
  EXPECT_FLOAT_EQ(gb::wrap_angle(1.0f), 1.0f);
  EXPECT_NEAR(gb::wrap_angle(float(3 * kPi / 2)), -kPi / 2, 1e-6);
  EXPECT_NEAR(gb::wrap_angle(float(-3 * kPi / 2)), kPi / 2, 1e-6);
  EXPECT_NEAR(gb::wrap_angle(7.0f), 7.0 - 2 * kPi, 1e-6);
  EXPECT_NEAR(gb::wrap_angle(-7.0f), -7.0 + 2 * kPi, 1e-6);
  EXPECT_NEAR(gb::wrap_angle(float(20 * kPi + 0.5)), 0.5, 1e-5);
  // float cannot hold pi itself; both ends come back within rounding of +-pi.
  EXPECT_NEAR(std::abs(gb::wrap_angle(float(kPi))), kPi, 1e-6);
  EXPECT_NEAR(std::abs(gb::wrap_angle(float(-kPi))), kPi, 1e-6);
  for (float x = -20.0f; x <= 20.0f; x += 0.37f) {
    float w = gb::wrap_angle(x);
    EXPECT_GE(w, -float(kPi));
    EXPECT_LE(w, float(kPi));
    EXPECT_NEAR(std::remainder(double(w) - double(x), 2 * kPi), 0.0, 1e-5);
  }
}

TEST(Math, WorldMatricesComposeParentTimesLocal) {
  std::vector<gb::Bone> bones = {{"a", -1, {{1, 0, 0}, {0, 0, float(kPi / 2)}}, false},
                                 {"b", 0, {{2, 0, 0}, {0, 0, 0}}, false}};
  std::vector<glm::mat4> world = gb::rest_world_matrices(bones);
  // Child at local (2,0,0) under a parent at (1,0,0) turned 90 degrees about Z: (1, 2, 0).
  EXPECT_NEAR(world[1][3].x, 1, 1e-6);
  EXPECT_NEAR(world[1][3].y, 2, 1e-6);
  EXPECT_NEAR(world[1][3].z, 0, 1e-6);
}

} // namespace

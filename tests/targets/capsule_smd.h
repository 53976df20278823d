// A finely tessellated textured capsule on two bones, written as a reference SMD at run time:
// the high-poly source of the simplification tests (about 40,000 triangles).
#pragma once

#include <glm/glm.hpp>

#include <filesystem>
#include <string>

namespace gb::test {

struct Capsule {
  float radius = 10.0f;
  float bottom = 10.0f; // z of the lower hemisphere's centre
  float top = 50.0f;    // z of the upper one's
  int segments = 100;   // around
  int rings = 200;      // from pole to pole
};

// Writes `path` (bones "root" at the origin and "upper" at z = 30; corners below z = 25 on the
// root, above z = 35 on "upper", split linearly between; u around, v from pole to pole, a seam
// at u = 0 / 1; texture "skin.bmp"). Returns the number of triangles written.
int write_capsule_smd(const std::filesystem::path& path, const Capsule& capsule = {});

// Distance from `p` to the capsule's exact surface.
float capsule_distance(const Capsule& capsule, const glm::vec3& p);

} // namespace gb::test

#include "tests/targets/capsule_smd.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <vector>

namespace gb::test {
namespace {

constexpr double kPi = 3.14159265358979323846;

struct Corner {
  glm::vec3 position, normal;
  glm::vec2 uv;
};

// The profile point at ring `i`: radius from the axis, height, and the normal's (r, z) parts.
void profile(const Capsule& c, int i, float* r, float* z, float* nr, float* nz) {
  const double arc = kPi * c.radius / 2, length = 2 * arc + (c.top - c.bottom);
  const double s = double(i) / c.rings * length;
  double angle = 0, centre = c.bottom;
  if (s < arc) {
    angle = s / c.radius - kPi / 2;
  } else if (s <= arc + (c.top - c.bottom)) {
    centre = c.bottom + (s - arc);
  } else {
    angle = (s - arc - (c.top - c.bottom)) / c.radius;
    centre = c.top;
  }
  *r = float(c.radius * std::cos(angle));
  *z = float(centre + c.radius * std::sin(angle));
  *nr = float(std::cos(angle));
  *nz = float(std::sin(angle));
  if (i == 0 || i == c.rings) *r = 0.0f;
}

Corner corner(const Capsule& c, int ring, int segment) {
  float r, z, nr, nz;
  profile(c, ring, &r, &z, &nr, &nz);
  const double a = 2 * kPi * segment / c.segments;
  const float ca = float(std::cos(a)), sa = float(std::sin(a));
  return {{r * ca, r * sa, z},
          {nr * ca, nr * sa, nz},
          {float(segment) / float(c.segments), 1.0f - float(ring) / float(c.rings)}};
}

void write_corner(std::FILE* f, const Corner& k) {
  const float upper = std::clamp((k.position.z - 25.0f) / 10.0f, 0.0f, 1.0f);
  std::fprintf(f, "0 %.6f %.6f %.6f %.6f %.6f %.6f %.6f %.6f 2 0 %.6f 1 %.6f\n", k.position.x,
               k.position.y, k.position.z, k.normal.x, k.normal.y, k.normal.z, k.uv.x, k.uv.y,
               1.0f - upper, upper);
}

} // namespace

int write_capsule_smd(const std::filesystem::path& path, const Capsule& c) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) return 0;
  std::fprintf(f, "version 1\nnodes\n0 \"root\" -1\n1 \"upper\" 0\nend\nskeleton\ntime 0\n"
                  "0 0 0 0 0 0 0\n1 0 0 30 0 0 0\nend\ntriangles\n");
  int triangles = 0;
  auto triangle = [&](const Corner& a, const Corner& b, const Corner& d) {
    std::fprintf(f, "skin.bmp\n");
    write_corner(f, a);
    write_corner(f, b);
    write_corner(f, d);
    ++triangles;
  };
  for (int i = 0; i < c.rings; ++i)
    for (int j = 0; j < c.segments; ++j) {
      const Corner a = corner(c, i, j), b = corner(c, i, j + 1);
      const Corner d = corner(c, i + 1, j + 1), e = corner(c, i + 1, j);
      if (i > 0) triangle(a, b, d);           // the bottom pole's quads are triangles
      if (i + 1 < c.rings) triangle(a, d, e); // and the top pole's
    }
  std::fprintf(f, "end\n");
  std::fclose(f);
  return triangles;
}

float capsule_distance(const Capsule& c, const glm::vec3& p) {
  const float z = std::clamp(p.z, c.bottom, c.top);
  return std::fabs(glm::length(p - glm::vec3(0.0f, 0.0f, z)) - c.radius);
}

} // namespace gb::test

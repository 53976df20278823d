// High-poly meshes fitted to the engine by simplification (issue #15, --max-triangles): what a
// modder would otherwise do by hand in Blender before a model from a modern pipeline (20,000 to
// 100,000 triangles) fits GoldSrc's few thousand.
//
// meshoptimizer 0.18 (Debian 12) has meshopt_simplify without attribute weights
// (meshopt_simplifyWithAttributes came in 0.20), so attributes are kept by the vertex remap
// instead: corners are made one vertex only when every attribute is equal (position, normal,
// texture coordinates, bone and skin weights, colour, material). Two vertices at one position
// with other attributes are a seam to meshoptimizer, which collapses a seam only along itself,
// so UV seams, hard edges and material borders keep their shape; meshopt_SimplifyLockBorder
// keeps open borders (a mesh's edge that another mesh continues) where they are. The simplifier
// only removes vertices and never moves one, so every kept corner is a source vertex with its
// own skin weights, and rigid rebinding works on the result as on the source.
#pragma once

#include "core/engine_limits.h"
#include "core/scene.h"

#include <cstddef>
#include <string>
#include <vector>

namespace gb {

struct SimplifyResult {
  size_t triangles_before = 0;
  size_t triangles_after = 0;
  float error = 0.0f; // meshoptimizer's resulting error, in model units (relative x its scale)
};

// Simplifies `mesh` towards at most `target_triangles` (meshoptimizer may stop above it where
// seams and borders allow no further collapse). Plain data in and out; deterministic.
SimplifyResult simplify_mesh(Mesh& mesh, size_t target_triangles);

// The triangle count within which every model fits `limits` however its vertices are shared:
// a triangle adds at most 3 vertices, so body_parts x min(triangles, vertices / 3)
// (goldsrc 32 x 682 = 21824, xash 32 x 5461 = 174752). The default of --max-triangles.
size_t default_max_triangles(const EngineLimits& limits);

// Simplifies the scene's meshes, each to its share of `max_triangles` (in proportion to its
// triangles), when the scene holds more; one report line per mesh simplified.
void simplify_to_budget(Scene& scene, size_t max_triangles, std::vector<std::string>* report);

} // namespace gb

// Meshes of a glTF/FBX/OBJ scene become Half-Life body parts. The engine shows one submodel
// per body part, so meshes that must all be seen go into one submodel where they can: meshes
// authored in the same bind pose are merged; a different bind pose needs a body part of its
// own. A submodel holds at most the target's unique vertices, normals and triangles
// (core/engine_limits.h; goldsrc: 2048, 2048, 20000; xash: 16384, 16384, 20000), counted as the
// compiler counts them (core/submodel_counts.h), so a bigger one is split into further body parts.
#pragma once

#include "core/engine_limits.h"
#include "core/scene.h"

#include <string>
#include <vector>

namespace gb {

// Replaces scene.meshes by the merged and split ones and sets scene.game.body_parts (one
// model each), when the scene has no body parts yet. Reports each merge and split; throws
// gb::Error (naming `source`) when more than `limits.body_parts` would be needed.
void build_body_parts(Scene& scene, const EngineLimits& limits, const std::string& source,
                      std::vector<std::string>* report);

// The counts the compiler would reach for `mesh` as one submodel (core/submodel_counts.h), and
// how many body parts build_body_parts would split it into for `limits`: for `info --target`.
struct SubmodelCount {
  size_t vertices = 0, normals = 0, triangles = 0, pieces = 1;
};
SubmodelCount count_submodel(const Scene& scene, const Mesh& mesh, const EngineLimits& limits);

} // namespace gb

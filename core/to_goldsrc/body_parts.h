// Meshes of a glTF/FBX/OBJ scene become Half-Life body parts. The engine shows one submodel
// per body part, so meshes that must all be seen go into one submodel where they can: meshes
// authored in the same bind pose are merged; a different bind pose needs a body part of its
// own. A submodel holds at most 2048 unique vertices, 2048 unique normals and 20000
// triangles (studiomdl's limits), so a bigger one is split into further body parts.
#pragma once

#include "core/scene.h"

#include <string>
#include <vector>

namespace gb {

struct SubmodelLimits {
  int vertices = 2048; // unique (bone, position) and, separately, (bone, normal) pairs
  int triangles = 20000;
  int body_parts = 32;
};

// Replaces scene.meshes by the merged and split ones and sets scene.game.body_parts (one
// model each), when the scene has no body parts yet. Reports each merge and split; throws
// gb::Error (naming `source`) when more than `limits.body_parts` would be needed.
void build_body_parts(Scene& scene, const SubmodelLimits& limits, const std::string& source,
                      std::vector<std::string>* report);

} // namespace gb

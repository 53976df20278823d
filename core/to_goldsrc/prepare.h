// A scene from glTF, FBX or OBJ (already in Half-Life units, Z up) made into one the
// compiler accepts and the engine shows as the artist meant: unused bones dropped and the
// skeleton fitted to the bone limit, every vertex rigidly bound to one bone (helper bones
// where weights were split), uvs where there were none, 8-bit power-of-two textures with
// GoldSrc names, body parts within the submodel limits, and one sequence per animation.
// Every change is reported; nothing is silent.
#pragma once

#include "core/engine_limits.h"
#include "core/rigging/rigid_rebind.h"
#include "core/scene.h"
#include "core/textures/scene_textures.h"
#include "core/to_goldsrc/body_parts.h"
#include "core/to_goldsrc/root_motion.h"

#include <string>
#include <vector>

namespace gb {

struct GoldsrcOptions {
  EngineLimits limits = kGoldsrcLimits; // --target: the engine the model is for
  int max_bones = 0;                    // --max-bones; 0: the target's (limits.bones)
  size_t max_triangles = 0; // --max-triangles; 0: default_max_triangles(limits) (simplify.h)
  RebindOptions rebind;
  TextureOptions textures;
  MotionMode motion = MotionMode::Auto; // --motion: what happens to root travel
  std::string source;                   // the input file, for messages
};

struct GoldsrcReport {
  std::vector<std::string> lines; // what was changed, in order
  RebindReport rebind;
  bool skinned = false; // some vertex had more than one weight
};

// Throws gb::Error before any work when the options ask for what the target cannot hold
// (a --max-texture whose square textures exceed its texture budget, more bones than it has).
void check_goldsrc_options(const GoldsrcOptions& options);

GoldsrcReport prepare_for_goldsrc(Scene& scene, const GoldsrcOptions& options);

} // namespace gb

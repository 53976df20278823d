// A scene from glTF, FBX or OBJ (already in Half-Life units, Z up) made into one the
// compiler accepts and the engine shows as the artist meant: unused bones dropped and the
// skeleton fitted to the bone limit, every vertex rigidly bound to one bone (helper bones
// where weights were split), uvs where there were none, 8-bit power-of-two textures with
// GoldSrc names, body parts within the submodel limits, and one sequence per animation.
// Every change is reported; nothing is silent.
#pragma once

#include "core/rigging/rigid_rebind.h"
#include "core/scene.h"
#include "core/textures/scene_textures.h"
#include "core/to_goldsrc/body_parts.h"
#include "core/to_goldsrc/root_motion.h"

#include <string>
#include <vector>

namespace gb {

struct GoldsrcOptions {
  // studiomdl stops at 128 bones (the engine's MAXSTUDIOBONES), so 127 reach the model.
  int max_bones = 127;
  RebindOptions rebind;
  TextureOptions textures;
  SubmodelLimits submodels;
  MotionMode motion = MotionMode::Auto; // --motion: what happens to root travel
  std::string source;                   // the input file, for messages
};

struct GoldsrcReport {
  std::vector<std::string> lines; // what was changed, in order
  RebindReport rebind;
  bool skinned = false; // some vertex had more than one weight
};

GoldsrcReport prepare_for_goldsrc(Scene& scene, const GoldsrcOptions& options);

} // namespace gb

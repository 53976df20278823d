// SMD writer: emits what studiomdl reads (LF, `version 1`, no blank lines, quoted names).
#pragma once

#include "core/scene.h"

#include <string>

namespace gb {

struct SmdWriteOptions {
  // Floats printed with enough digits (%.9g) that they read back bit-exact.
  bool lossless = false;
  // Source-style vertex lines with every weight (`... <n> <bone> <weight> ...`).
  bool weight_links = false;
};

// A reference SMD: nodes (every scene bone), skeleton (time 0 = the mesh's bind pose),
// triangles of scene.meshes[mesh].
std::string write_smd_reference(const Scene& scene, int mesh, const SmdWriteOptions& options = {});
// An animation SMD: nodes (every scene bone), one time block per frame with the bones that
// scene.animations[animation] animates.
std::string write_smd_animation(const Scene& scene, int animation,
                                const SmdWriteOptions& options = {});

} // namespace gb

// SMD writer: emits what studiomdl reads (LF, `version 1`, no blank lines, quoted names).
#pragma once

#include "core/scene.h"

#include <string>

namespace gb {

struct SmdWriteOptions {
  // Floats printed with enough digits that they read back bit-exact (shortest round-trip form
  // of std::to_chars); otherwise 6 decimals.
  bool lossless = false;
  // Source-style vertex lines with every weight (`... <n> <bone> <weight> ...`).
  bool weight_links = false;
};

// A reference SMD: nodes (every scene bone), skeleton (time 0 = the mesh's bind pose),
// triangles of scene.meshes[mesh].
std::string write_smd_reference(const Scene& scene, int mesh, const SmdWriteOptions& options = {});
// An animation SMD: nodes (every scene bone), one time block per frame (times first_frame..)
// listing every bone: the bones scene.animations[animation] animates with their poses, the
// others with their rest pose (studiomdl would zero a bone missing from a time block).
// Both throw gb::Error when the scene cannot be written as an SMD (bone names with quotes or
// line breaks, parents after children, indices out of range, empty or "end" texture names).
std::string write_smd_animation(const Scene& scene, int animation,
                                const SmdWriteOptions& options = {});

} // namespace gb

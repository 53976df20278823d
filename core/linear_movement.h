// Motion extraction undone: a compiled walk has its travel removed (LX/LY/LZ) and kept as one
// vector per sequence; viewers and decompiled sources want the character to walk again.
#pragma once

#include "core/scene.h"

namespace gb {

// Adds Sequence::linear_movement * frame / (frames - 1) back to the root bones of every blend
// animation of every sequence that has LX, LY or LZ, turning the engine-axes vector into the
// SMD frame first ((x, y, z) -> (y, -x, z), the inverse of studiomdl's 90 degree turn). An
// animation shared by several sequences is changed once, by the first such sequence.
void restore_linear_movement(Scene& scene);

} // namespace gb

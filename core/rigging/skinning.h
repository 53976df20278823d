// How far a rigid binding (one bone per vertex, as the engine allows) lands from the source's
// own linear blend skinning. At a frame with bone world matrices W and bind matrices B:
//   source  p = sum_j w_j * W_j * inverse(B_j) * p_bind   (Vertex::weights, normalised)
//   rigid   p = W_b * inverse(B_b) * p_bind                (b = Vertex::bone)
// and the error of a vertex at that frame is the distance between the two, in scene units.
// Frames: the rest pose (every bone at Bone::rest) and every frame of the measured animations.
// A vertex is a distinct (position, weights, bone) of a mesh; vertices with empty weights are
// rigid by construction and are not sampled.
#pragma once

#include "core/scene.h"

#include <cstddef>
#include <vector>

namespace gb {

struct SkinningError {
  double mean = 0.0; // over (vertex, frame) pairs
  double max = 0.0;
  size_t samples = 0;
};

// Error of the scene's current rigid binding (Vertex::bone, with helper bones posed by the
// animations as they are) against the source skinning given by Vertex::weights. `animations`:
// indices into scene.animations to measure over (empty = all), always plus the rest pose.
// Throws gb::Error when an animation, bind pose or bone index does not fit the skeleton.
SkinningError rigid_binding_error(const Scene& scene, const std::vector<int>& animations = {});

} // namespace gb

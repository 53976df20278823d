// An independent pose of a model straight from its scene inputs (the SMD data a QC loaded),
// written from studiomdl-behaviour.md §5, §7 and §10 without any compiler code, so that tests
// can hold a compiled .mdl against what its sources say.
#pragma once

#include "core/scene.h"

#include <string>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

namespace gb::test {

// One corner of a body model's triangles, bound to its bone, in that bone's local space.
struct SourceCorner {
  std::string bone;
  int scene_bone = 0;
  glm::vec3 local{0.0f};
};

// Every triangle corner of `model` (scale applied), made bone-local with its mesh's bind pose.
std::vector<SourceCorner> source_corners(const Scene& scene, const BodyModel& model);

// Number of frames the sequence plays (blend 0's SMD times inside the frame range).
int source_frame_count(const Scene& scene, const Sequence& sequence);

// Model-space matrices of every scene bone at `frame` (0 = the sequence's first frame) of
// blend `blend`, in the engine frame: root bones turned by 90 + rotate degrees about Z after
// the sequence origin is subtracted, positions scaled, loop fix-up, LX/LY/LZ extraction and
// XR/YR/ZR freezing applied as studiomdl does. `body_scale` scales bones the animation lacks.
std::vector<glm::mat4> source_bone_matrices(const Scene& scene, const Sequence& sequence, int blend,
                                            int frame, float body_scale);

} // namespace gb::test

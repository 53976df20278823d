// Rigid rebinding (issue #5): the engine binds every vertex to one bone, so skinned vertices
// must each end on a single bone. Three ways:
//  - MaxWeight: the heaviest influence (ties: lowest bone index), the baseline;
//  - MinError: among the influences, the bone whose rigid motion stays closest to the source
//    skinning, squared distance summed over every frame (see skinning.h);
//  - Helpers: vertices split between two joints are grouped by that pair and their rounded
//    weight ratio, each group gets a helper bone baked as the rigid blend of the two joints
//    (helper_groups.h), within the bone budget, keeping the groups that remove the most error;
//    every other vertex takes its MinError bone.
#pragma once

#include "core/engine_limits.h"
#include "core/rigging/skinning.h"
#include "core/scene.h"

#include <string>

namespace gb {

enum class RebindMethod { MaxWeight, MinError, Helpers };

struct RebindOptions {
  RebindMethod method = RebindMethod::Helpers;
  float helper_step = 0.25f; // --helper-step: weight ratios are rounded to multiples of this
  int max_bones = kGoldsrcLimits.bones; // total bone budget the helpers must stay within
};

struct RebindReport {
  SkinningError max_weight; // the baseline: every vertex on its heaviest weight
  SkinningError result;     // the method used
  int helper_bones = 0;
  int helper_vertices = 0; // vertices bound to a helper
};

// Sets Vertex::bone of every skinned vertex; for Helpers appends helper bones (Bone::helper =
// true) to scene.bones and extends every Mesh::bind_pose and every Animation (bone_count,
// bone_present = 1, poses) with them. Keeps Vertex::weights (naming original bones) so errors
// can be measured again later. Errors are over every animation plus the rest pose.
// Deterministic. Throws gb::Error when helper_step is not in (0, 1] or the scene's animations,
// bind poses or bone indices do not fit its skeleton.
RebindReport rebind_rigidly(Scene& scene, const RebindOptions& options);

// Parses "max-weight" | "min-error" | "helpers" (CLI --rebind); throws gb::Error otherwise.
RebindMethod parse_rebind_method(const std::string& text);

} // namespace gb

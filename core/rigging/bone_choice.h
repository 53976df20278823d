// One bone per vertex without new bones: the heaviest influence, or the influence whose rigid
// transform stays closest to the source skinning over every frame.
#pragma once

#include "core/rigging/skin_samples.h"

#include <vector>

namespace gb {

// The heaviest weight; ties go to the lowest bone index (not to the first slot: files whose
// weights are not sorted would otherwise bind to a light influence).
int heaviest_bone(const std::vector<BoneWeight>& weights);

struct BoneChoice {
  int bone = 0;
  double squared_error = 0.0; // summed over the frames
};

// Among the point's influences, the bone with the least squared error summed over the frames;
// ties go to the heavier weight, then the lower bone index.
BoneChoice min_error_bone(const SkinSamples& samples, size_t point);

} // namespace gb

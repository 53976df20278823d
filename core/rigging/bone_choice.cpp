#include "core/rigging/bone_choice.h"

#include <algorithm>

namespace gb {
namespace {

// Heavier first, then lower bone index.
bool heavier(const BoneWeight& a, const BoneWeight& b) {
  return a.weight != b.weight ? a.weight > b.weight : a.bone < b.bone;
}

} // namespace

int heaviest_bone(const std::vector<BoneWeight>& weights) {
  return std::min_element(weights.begin(), weights.end(), heavier)->bone;
}

BoneChoice min_error_bone(const SkinSamples& samples, size_t point) {
  std::vector<BoneWeight> candidates = samples.points.points[point].weights;
  std::sort(candidates.begin(), candidates.end(), heavier);
  BoneChoice best{candidates[0].bone, squared_rigid_error(samples, point, candidates[0].bone)};
  for (size_t i = 1; i < candidates.size(); ++i) {
    const double error = squared_rigid_error(samples, point, candidates[i].bone);
    if (error < best.squared_error) best = {candidates[i].bone, error};
  }
  return best;
}

} // namespace gb

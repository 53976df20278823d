#include "core/rigging/skinning.h"

#include "core/rigging/skin_samples.h"

namespace gb {

SkinningError rigid_binding_error(const Scene& scene, const std::vector<int>& animations) {
  const SkinSamples samples = sample_skin(scene, animations);
  std::vector<int> bones;
  bones.reserve(samples.points.points.size());
  for (const SkinPoint& point : samples.points.points) bones.push_back(point.bone);
  return rigid_error(samples, bones);
}

} // namespace gb

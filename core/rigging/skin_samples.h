// What rigid bindings are measured against, computed once: the frames, the skinning transforms
// of every bind pose at every frame, and every point's source (blend-skinned) position at
// every frame.
#pragma once

#include "core/rigging/skin_frames.h"
#include "core/rigging/skin_points.h"
#include "core/rigging/skinning.h"

#include <vector>

namespace gb {

struct SkinSamples {
  SkinPoints points;
  MeasuredFrames frames;
  std::vector<SkinTransforms> skins; // per SkinPoints::bind_meshes entry
  size_t frame_count = 0;
  std::vector<glm::vec3> source; // [point * frame_count + frame]
  const glm::vec3* source_of(size_t point) const { return source.data() + point * frame_count; }
  const SkinTransforms& skin_of(size_t point) const {
    return skins[size_t(points.points[point].bind)];
  }
};

SkinSamples sample_skin(const Scene& scene, const std::vector<int>& animations);

// Distances of point i bound rigidly to bones[i] (a bone of the sampled skeleton).
SkinningError rigid_error(const SkinSamples& samples, const std::vector<int>& bones);

// Squared distance of point `point` bound to `bone`, summed over the frames.
double squared_rigid_error(const SkinSamples& samples, size_t point, int bone);

// Sum over f < frames of |matrices[f * stride] * point - source[f]|^2: one rigid motion (a
// bone's column of SkinTransforms, stride = bone count, or a helper's matrices, stride 1)
// against a point's source positions.
double squared_distance_sum(const glm::mat4* matrices, size_t stride, const glm::vec4& point,
                            const glm::vec3* source, size_t frames);

} // namespace gb

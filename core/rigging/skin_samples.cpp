#include "core/rigging/skin_samples.h"

#include <algorithm>

namespace gb {

SkinSamples sample_skin(const Scene& scene, const std::vector<int>& animations) {
  SkinSamples samples;
  samples.points = skin_points(scene);
  samples.frames = measure_frames(scene, animations);
  for (int mesh : samples.points.bind_meshes)
    samples.skins.push_back(
        skin_transforms(scene.bones, samples.frames, scene.meshes[size_t(mesh)].bind_pose));
  samples.frame_count = samples.frames.world.size();
  samples.source.reserve(samples.points.points.size() * samples.frame_count);
  for (const SkinPoint& point : samples.points.points) {
    const SkinTransforms& skin = samples.skins[size_t(point.bind)];
    for (size_t f = 0; f < samples.frame_count; ++f)
      samples.source.push_back(blend_skinned(skin.frame(f), point.weights, point.position));
  }
  return samples;
}

SkinningError rigid_error(const SkinSamples& samples, const std::vector<int>& bones) {
  SkinningError error;
  double sum = 0.0;
  for (size_t i = 0; i < samples.points.points.size(); ++i) {
    const SkinTransforms& skin = samples.skin_of(i);
    const glm::vec4 p(samples.points.points[i].position, 1.0f);
    const glm::vec3* source = samples.source_of(i);
    for (size_t f = 0; f < samples.frame_count; ++f) {
      const glm::vec3 rigid(skin.frame(f)[size_t(bones[i])] * p);
      const double distance = glm::length(glm::dvec3(rigid) - glm::dvec3(source[f]));
      sum += distance;
      error.max = std::max(error.max, distance);
      ++error.samples;
    }
  }
  if (error.samples) error.mean = sum / double(error.samples);
  return error;
}

double squared_rigid_error(const SkinSamples& samples, size_t point, int bone) {
  const SkinTransforms& skin = samples.skin_of(point);
  return squared_distance_sum(skin.frame(0) + bone, skin.bone_count,
                              glm::vec4(samples.points.points[point].position, 1.0f),
                              samples.source_of(point), samples.frame_count);
}

double squared_distance_sum(const glm::mat4* matrices, size_t stride, const glm::vec4& point,
                            const glm::vec3* source, size_t frames) {
  double sum = 0.0;
  for (size_t f = 0; f < frames; ++f) {
    const glm::dvec3 d =
        glm::dvec3(glm::vec3(matrices[f * stride] * point)) - glm::dvec3(source[f]);
    sum += glm::dot(d, d);
  }
  return sum;
}

} // namespace gb

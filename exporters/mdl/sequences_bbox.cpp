// Sequence bounding boxes (studiomdl-behaviour.md §10.10): every vertex of every model posed by
// every unquantised frame of every blend.
#include "core/math.h"
#include "exporters/mdl/sequence_steps.h"

#include <algorithm>

#include <glm/common.hpp>

#include <glm/vec4.hpp>

namespace gb::compile {
namespace {

// The compiled hierarchy in the form core/math.h poses.
std::vector<Bone> hierarchy(const std::vector<compiled::Bone>& bones) {
  std::vector<Bone> out(bones.size());
  for (size_t i = 0; i < bones.size(); ++i) out[i].parent = bones[i].parent;
  return out;
}

std::vector<BonePose> frame_poses(const BlendPoses& blend, int frame) {
  const auto begin = blend.poses.begin() + ptrdiff_t(frame) * blend.bone_count;
  return std::vector<BonePose>(begin, begin + blend.bone_count);
}

// Grows [min, max] by one model's vertices under the given bone matrices.
void grow_by_model(const compiled::SubModel& model, const std::vector<glm::mat4>& world,
                   glm::vec3& min, glm::vec3& max, bool& any) {
  for (size_t v = 0; v < model.vertices.size() && v < model.vertex_bones.size(); ++v) {
    const size_t bone = model.vertex_bones[v];
    if (bone >= world.size()) continue;
    const glm::vec3 p = glm::vec3(world[bone] * glm::vec4(model.vertices[v], 1.0f));
    min = any ? glm::min(min, p) : p;
    max = any ? glm::max(max, p) : p;
    any = true;
  }
}

} // namespace

// Valve starts the box at +9999 / -9999 and so writes those values when there is no vertex;
// we write 0..0 then (an empty box the engine treats as a point), and otherwise the real
// minimum and maximum, which is what Valve's start values produce too.
void sequence_bounds(const SequenceFrames& frames, const compiled::Model& model, glm::vec3& min,
                     glm::vec3& max) {
  const std::vector<Bone> bones = hierarchy(model.bones);
  bool any = false;
  min = max = glm::vec3(0.0f);
  for (const BlendPoses& blend : frames.blends)
    for (int f = 0; f < blend.frame_count; ++f) {
      const std::vector<glm::mat4> world = world_matrices(bones, frame_poses(blend, f));
      for (const compiled::BodyPart& part : model.body_parts)
        for (const compiled::SubModel& sub : part.models) grow_by_model(sub, world, min, max, any);
    }
}

} // namespace gb::compile

// Posing a compiled model the way the engine does for integer frames (mdl-v10.md §13.2-13.3):
// channel value = bone default + stored value * scale, bone matrix = parent * [R | t] with the
// Half-Life Euler convention (core/math.h). No controllers, no interpolation, no blending.
#pragma once

#include "core/scene.h"
#include "formats/mdl/compiled_model.h"

#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

namespace gb::mdl {

// The default (bind) pose: every bone at its `value`.
std::vector<BonePose> default_pose(const compiled::Model& model);

// Local pose of every bone at integer `frame` of `blend` of `sequence`. Throws gb::Error when
// an index is out of range or a stream does not cover the frame.
std::vector<BonePose> sequence_pose(const compiled::Model& model, int sequence, int blend,
                                    int frame);

// Every frame of one blend, frame-major: result[frame * bones + bone]. Decodes each stream
// once, so this is the way to pose whole animations.
std::vector<BonePose> sequence_frames(const compiled::Model& model, int sequence, int blend);

// Model-space matrices, parents first. Throws gb::Error when a parent does not precede its bone.
std::vector<glm::mat4> bone_matrices(const compiled::Model& model,
                                     const std::vector<BonePose>& local_poses);

// Model-space vertex positions / normals (rotation part only) of one submodel. Throws gb::Error
// when a vertex names a bone without a matrix.
std::vector<glm::vec3> posed_vertices(const compiled::SubModel& model,
                                      const std::vector<glm::mat4>& bone_matrices);
std::vector<glm::vec3> posed_normals(const compiled::SubModel& model,
                                     const std::vector<glm::mat4>& bone_matrices);

} // namespace gb::mdl

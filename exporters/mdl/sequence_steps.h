// Private helpers of the bone-table, sequence and link steps (compile_steps.h). Plain data in,
// plain data out; each function lives in the file its comment names.
#pragma once

#include "core/scene.h"
#include "exporters/mdl/compile_steps.h"
#include "formats/mdl/compiled_model.h"

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

namespace gb::compile {

// ---- bone_table.cpp ----

// Per Scene::bones entry: 1 when $mirrorbone names it (exact name) or one of its ancestors.
std::vector<uint8_t> mirrored_scene_bones(const Scene& scene);

// Index of the compiled bone called `name`, ASCII case ignored (renamed name first, then the
// scene's original name); -1 when there is none.
int find_compiled_bone(const Scene& scene, const BoneTable& table, const std::string& name);
// Same, but a missing bone is an error naming `what` refers to it (controllers, attachments,
// hitboxes, hit groups).
int require_compiled_bone(const Scene& scene, const BoneTable& table, const CompileOptions& options,
                          const std::string& bone, const std::string& what);

// ---- sequences_frames.cpp ----

// The poses of one blend in compiled-bone order: frame-major, frame_count x bone_count.
struct BlendPoses {
  int frame_count = 0;
  int bone_count = 0;
  std::vector<BonePose> poses;
  BonePose& at(int frame, int bone) { return poses[size_t(frame) * bone_count + bone]; }
  const BonePose& at(int frame, int bone) const { return poses[size_t(frame) * bone_count + bone]; }
};

// One sequence's frames as studiomdl holds them after reading its SMDs (§6, §10.1): within
// the `frame` range, root bones moved by the origin and turned, scaled, mirrored, wrapped.
struct SequenceFrames {
  int first_frame = 0; // SMD time of frame 0
  int frame_count = 0;
  std::vector<BlendPoses> blends;
};

SequenceFrames read_sequence_frames(const Scene& scene, const Sequence& sequence,
                                    const BoneTable& table, const CompileOptions& options,
                                    std::vector<std::string>* messages);

// ---- motion.cpp ----

// §10.2: the last frame takes frame 0's rotations and the translations LX/LY/LZ do not cover.
void fix_up_loop(SequenceFrames& frames, uint32_t motion);

// §10.4: removes the LX/LY/LZ displacement of bone 0 of blend 0 from every root bone of every
// blend, spread linearly over the frames; returns it (linearmovement, engine axes).
glm::vec3 extract_linear_motion(SequenceFrames& frames, uint32_t motion,
                                const std::vector<compiled::Bone>& bones);

// §10.5: XR/YR/ZR freeze the root bones' rotation on that axis at frame 0.
void freeze_root_rotations(SequenceFrames& frames, uint32_t motion,
                           const std::vector<compiled::Bone>& bones);

// ---- quantize.cpp ----

// Difference of a pose channel (0..5 = X Y Z XR YR ZR) from the bone default; rotations are
// wrapped once into [-pi, pi), as studiomdl does.
float channel_delta(const BonePose& pose, const compiled::Bone& bone, int channel);

// Step size for a channel whose deltas span [low, high] (§10.9).
float choose_scale(float low, float high);

// Fills bones[i].scale from every delta of every sequence (§10.9).
void choose_quantisation_scales(std::span<const SequenceFrames> sequences,
                                std::vector<compiled::Bone>& bones);

// delta / scale truncated toward zero into an i16 (§10.11).
int16_t quantize_delta(float delta, float scale);

// Quantised, run-length encoded streams of one sequence: blends[b][bone].
std::vector<std::vector<compiled::BoneAnimation>>
encode_sequence_animation(const SequenceFrames& frames, const std::vector<compiled::Bone>& bones);

// ---- sequences_bbox.cpp ----

// §10.10: bounds of every vertex of every model posed by every (unquantised) frame of every
// blend. With no vertices at all the box is 0..0.
void sequence_bounds(const SequenceFrames& frames, const compiled::Model& model, glm::vec3& min,
                     glm::vec3& max);

// ---- transitions.cpp ----

// §12: model.transition_nodes and model.transitions from the sequences' entry/exit nodes.
void build_transition_table(compiled::Model& model);

// ---- sequence_groups.cpp ----

// Bytes studiomdl counts for a sequence when packing automatic groups (§13).
size_t sequence_animation_bytes(const compiled::Sequence& sequence);

// §13: model.sequence_groups and every sequence's group, explicit or automatic.
void assign_sequence_groups(const Scene& scene, compiled::Model& model,
                            std::vector<std::string>* messages);

// ---- links_hitboxes.cpp ----

// §9: explicit $hbox entries, or automatic boxes from the model's vertices.
void compile_hitboxes(const Scene& scene, const BoneTable& table, const CompileOptions& options,
                      compiled::Model& model, std::vector<std::string>* messages);

} // namespace gb::compile

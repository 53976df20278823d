// compile_sequences (studiomdl-behaviour.md §10, §12, §13): the per-sequence steps in Valve's
// order, then the model-wide ones (quantisation scales, streams, transitions, groups).
#include "core/error.h"
#include "exporters/mdl/sequence_steps.h"
#include "formats/mdl/mdl_layout.h"

#include <algorithm>

namespace gb::compile {
namespace {

void check_sequence_count(const Scene& scene, const CompileOptions& options) {
  if (scene.game.sequences.size() > size_t(options.limits.sequences))
    fail_in_file(options.source_name, "model has " + std::to_string(scene.game.sequences.size()) +
                                          " sequences, the engine allows " +
                                          std::to_string(options.limits.sequences) +
                                          ": remove sequences or split the model");
}

void check_event_counts(const Sequence& sequence, const CompileOptions& options) {
  if (sequence.events.size() > size_t(options.limits.events))
    fail_in_file(options.source_name,
                 "sequence \"" + sequence.name + "\" has " +
                     std::to_string(sequence.events.size()) + " events, the engine allows " +
                     std::to_string(options.limits.events) + ": remove events");
  if (sequence.pivots.size() > size_t(options.limits.pivots))
    fail_in_file(options.source_name,
                 "sequence \"" + sequence.name + "\" has " +
                     std::to_string(sequence.pivots.size()) + " pivots, the engine allows " +
                     std::to_string(options.limits.pivots) + ": remove pivots");
}

// An absolute SMD frame made relative to the first stored frame, clamped into the sequence
// (§10.3); `what` names it in the message printed when it had to move.
int relative_frame(int frame, const SequenceFrames& frames, const Sequence& sequence,
                   const std::string& what, std::vector<std::string>* messages) {
  const int last = frames.first_frame + frames.frame_count - 1;
  const int clamped = std::clamp(frame, frames.first_frame, last);
  if (clamped != frame && messages)
    messages->push_back("sequence \"" + sequence.name + "\": " + what + " at frame " +
                        std::to_string(frame) + " is outside frames " +
                        std::to_string(frames.first_frame) + ".." + std::to_string(last) +
                        ", clamped to " + std::to_string(clamped));
  return clamped - frames.first_frame;
}

void copy_events(const Sequence& sequence, const SequenceFrames& frames, compiled::Sequence& out,
                 std::vector<std::string>* messages) {
  for (const Event& event : sequence.events) {
    const std::string what = "event " + std::to_string(event.event);
    out.events.push_back({relative_frame(event.frame, frames, sequence, what, messages),
                          event.event, event.options});
  }
  for (const Pivot& pivot : sequence.pivots) {
    const std::string what = "pivot " + std::to_string(pivot.index);
    compiled::Pivot compiled;
    compiled.start = relative_frame(pivot.start, frames, sequence, what, messages);
    compiled.end = relative_frame(pivot.end, frames, sequence, what, messages);
    out.pivots.push_back(compiled);
  }
}

// The descriptor fields copied from the QC.
compiled::Sequence describe(const Sequence& sequence, const SequenceFrames& frames) {
  compiled::Sequence out;
  out.name = sequence.name;
  out.fps = sequence.fps;
  out.flags = sequence.loop ? mdl::kSequenceLooping : 0;
  out.activity = sequence.activity;
  out.activity_weight = sequence.activity_weight;
  out.frame_count = frames.frame_count;
  out.motion_type = sequence.motion;
  out.motion_bone = 0;
  for (size_t axis = 0; axis < 2; ++axis) {
    const BlendAxis& blend = sequence.blend_axes[axis];
    // An unused second axis stays all zero as Valve writes it (its defaults are 0..1 for axis 0
    // only); an unused first axis keeps the scene's 0..1.
    if (axis == 1 && blend.type == 0) continue;
    out.blend_type[axis] = int32_t(blend.type);
    out.blend_start[axis] = blend.start;
    out.blend_end[axis] = blend.end;
  }
  out.group = sequence.group;
  out.entry_node = sequence.entry_node;
  out.exit_node = sequence.exit_node;
  out.node_flags = sequence.reversible ? mdl::kNodeReversible : 0;
  return out;
}

// §10.1-§10.5 and §10.10 for one sequence; the frames are kept for quantisation.
compiled::Sequence compile_one(const Scene& scene, const Sequence& sequence, const BoneTable& table,
                               const CompileOptions& options, const compiled::Model& model,
                               SequenceFrames& frames, std::vector<std::string>* messages) {
  check_event_counts(sequence, options);
  frames = read_sequence_frames(scene, sequence, table, options, messages);
  if (sequence.loop) fix_up_loop(frames, sequence.motion);
  compiled::Sequence out = describe(sequence, frames);
  copy_events(sequence, frames, out, messages);
  out.linear_movement = extract_linear_motion(frames, sequence.motion, model.bones);
  freeze_root_rotations(frames, sequence.motion, model.bones);
  sequence_bounds(frames, model, out.bbmin, out.bbmax);
  return out;
}

} // namespace

void compile_sequences(const Scene& scene, const BoneTable& table, const CompileOptions& options,
                       compiled::Model& model, std::vector<std::string>* messages) {
  check_sequence_count(scene, options);
  if (model.bones.size() != table.bones.size()) model.bones = table.bones;
  std::vector<SequenceFrames> frames(scene.game.sequences.size());
  model.sequences.clear();
  for (size_t i = 0; i < scene.game.sequences.size(); ++i)
    model.sequences.push_back(
        compile_one(scene, scene.game.sequences[i], table, options, model, frames[i], messages));
  choose_quantisation_scales(frames, model.bones);
  for (size_t i = 0; i < frames.size(); ++i)
    model.sequences[i].blends = encode_sequence_animation(frames[i], model.bones);
  build_transition_table(model);
  assign_sequence_groups(scene, model, messages);
}

} // namespace gb::compile

// $sequencegroup / $sequence: every option written explicitly inside a brace block, events in
// braces of their own, so that the reader resets nothing it should keep.
#include "core/hl_names.h"
#include "core/strings.h"
#include "exporters/qc/qc_text.h"

#include <set>

namespace gb::qcw {

namespace {

// Names the $sequence reader takes as options rather than SMD names.
bool reads_as_option(const std::string& name) {
  static const std::set<std::string> words = {
      "{",    "}",     "deform", "event", "pivot", "fps",        "origin",      "rotate",   "scale",
      "loop", "frame", "frames", "blend", "node",  "transition", "rtransition", "animation"};
  return words.count(to_lower_ascii(name)) || motion_flag(name) ||
         starts_with_ignore_case(name, "ACT_");
}

std::string motion_names(uint32_t motion) {
  std::string text;
  for (uint32_t bit = 1; bit < kMotionRLoop; bit <<= 1)
    if (motion & bit) text += " " + motion_name(bit);
  return text;
}

// Only axis 0: a QC `blend` always sets that one (studiomdl), so axis 1 cannot be written.
void write_blends(const Sequence& seq, std::string& out) {
  const BlendAxis& blend = seq.blend_axes[0];
  if (!blend.type) return;
  out += "  blend " + motion_name(blend.type) + " " + format_float(blend.start) + " " +
         format_float(blend.end) + "\n";
}

void write_nodes(const Sequence& seq, std::string& out) {
  const std::string entry = std::to_string(seq.entry_node), exit = std::to_string(seq.exit_node);
  if (seq.reversible)
    out += "  rtransition " + entry + " " + exit + "\n";
  else if (seq.entry_node != seq.exit_node)
    out += "  transition " + entry + " " + exit + "\n";
  else if (seq.entry_node)
    out += "  node " + entry + "\n";
}

void write_sequence(const Scene& scene, const Sequence& seq, std::string& out) {
  out += "$sequence " + quote(seq.name) + " {\n";
  for (int blend : seq.blends) {
    const std::string& name = scene.animations[size_t(blend)].name;
    out += reads_as_option(name) ? "  animation " + quote(name) + "\n" : "  " + quote(name) + "\n";
  }
  out += "  fps " + format_float(seq.fps) + "\n";
  if (seq.loop) out += "  loop\n";
  if (seq.motion) out += " " + motion_names(seq.motion) + "\n";
  out += "  frame " + std::to_string(seq.frame_start) + " " + std::to_string(seq.frame_end) + "\n";
  out += "  origin " + format_float(seq.origin.x) + " " + format_float(seq.origin.y) + " " +
         format_float(seq.origin.z) + "\n";
  out += "  rotate " + format_float(seq.rotate_degrees) + "\n";
  out += "  scale " + format_float(seq.scale) + "\n";
  write_blends(seq, out);
  write_nodes(seq, out);
  if (seq.activity || !seq.activity_name.empty()) {
    std::string name =
        seq.activity_name.empty() ? "ACT_" + std::to_string(seq.activity) : seq.activity_name;
    out += "  " + name + " " + std::to_string(seq.activity_weight) + "\n";
  }
  for (const auto& pivot : seq.pivots)
    out += "  pivot " + std::to_string(pivot.index) + " " + std::to_string(pivot.start) + " " +
           std::to_string(pivot.end) + "\n";
  for (const auto& event : seq.events) {
    out += "  { event " + std::to_string(event.event) + " " + std::to_string(event.frame);
    if (!event.options.empty()) out += " " + quote(event.options);
    out += " }\n";
  }
  out += "}\n";
}

} // namespace

void write_sequences(const FilePlan& plan, std::string& out) {
  const GameData& game = plan.scene.game;
  size_t group = 0;
  auto open_group = [&]() {
    ++group;
    out += "$sequencegroup " + quote(game.sequence_groups[group].label) + "\n";
  };
  for (const auto& seq : game.sequences) {
    // Groups can only be opened in order; a sequence of an earlier group stays in the current.
    while (group + 1 < game.sequence_groups.size() && int(group) < seq.group) open_group();
    write_sequence(plan.scene, seq, out);
  }
  while (group + 1 < game.sequence_groups.size()) open_group();
}

} // namespace gb::qcw

// Sequence groups (studiomdl-behaviour.md §13, mdl-v10.md §7): explicit $sequencegroup labels
// or automatic packing under $sequencegroupsize / -g.
#include "core/engine_limits.h"
#include "core/error.h"
#include "exporters/mdl/sequence_steps.h"
#include "formats/mdl/mdl_layout.h"

#include <algorithm>
#include <cstdio>

namespace gb::compile {
namespace {

constexpr int kAutomaticLimitKib = 1024; // groups are automatic only below 1 MiB

// "models/strooper.mdl" -> "strooper" (either slash, extension dropped).
std::string model_base_name(const std::string& model_name) {
  const size_t slash = model_name.find_last_of("/\\");
  std::string base = slash == std::string::npos ? model_name : model_name.substr(slash + 1);
  const size_t dot = base.find_last_of('.');
  if (dot != std::string::npos) base.resize(dot);
  return base;
}

std::string group_file_name(const std::string& base, size_t group) {
  char digits[16];
  std::snprintf(digits, sizeof digits, "%02zu", group);
  return "models\\" + base + digits + ".mdl";
}

// Sequences with an activity stay in group 0; the others fill groups 1, 2, ... in order, a new
// group starting when the next sequence would pass the limit of a non-empty group. Group 1
// exists even when it stays empty (Valve then writes a header-only file).
size_t pack_automatic_groups(compiled::Model& model, size_t limit_bytes) {
  size_t group = 1, used = 0;
  bool group_empty = true;
  for (compiled::Sequence& sequence : model.sequences) {
    if (sequence.activity != 0) {
      sequence.group = 0;
      continue;
    }
    const size_t bytes = sequence_animation_bytes(sequence);
    if (used + bytes > limit_bytes && !group_empty) {
      ++group;
      used = 0;
    }
    sequence.group = int(group);
    used += bytes;
    group_empty = false;
  }
  return group + 1;
}

size_t explicit_groups(const Scene& scene, compiled::Model& model) {
  const size_t count = std::max<size_t>(1, scene.game.sequence_groups.size());
  for (size_t i = 0; i < model.sequences.size(); ++i) {
    const int group = scene.game.sequences[i].group;
    if (group < 0 || size_t(group) >= count)
      fail_in_file(scene.game.model_name, "sequence \"" + model.sequences[i].name +
                                              "\" is in sequence group " + std::to_string(group) +
                                              ", the model declares " + std::to_string(count));
    model.sequences[i].group = group;
  }
  return count;
}

void check_group_count(const Scene& scene, size_t count) {
  if (count > size_t(kGoldsrcLimits.sequence_groups))
    fail_in_file(scene.game.model_name,
                 "model uses " + std::to_string(count) + " sequence groups, the engine allows " +
                     std::to_string(kGoldsrcLimits.sequence_groups) +
                     ": raise $sequencegroupsize or merge $sequencegroup sections");
}

} // namespace

size_t sequence_animation_bytes(const compiled::Sequence& sequence) {
  size_t bytes = 0;
  for (const std::vector<compiled::BoneAnimation>& blend : sequence.blends)
    for (const compiled::BoneAnimation& bone : blend) {
      bytes += sizeof(mdl::Anim);
      for (const std::vector<uint16_t>& channel : bone.channels) bytes += 2 * channel.size();
    }
  return bytes;
}

void assign_sequence_groups(const Scene& scene, compiled::Model& model,
                            std::vector<std::string>* messages) {
  const bool explicit_labels = scene.game.sequence_groups.size() > 1;
  const int kib = scene.game.sequence_group_size_kib;
  const bool automatic = !explicit_labels && kib > 0 && kib < kAutomaticLimitKib;
  if (explicit_labels && kib > 0 && messages)
    messages->push_back("$sequencegroupsize ignored: the QC uses $sequencegroup");
  const size_t count =
      automatic ? pack_automatic_groups(model, size_t(kib) * 1024) : explicit_groups(scene, model);
  check_group_count(scene, count);
  const std::string base = model_base_name(scene.game.model_name);
  model.sequence_groups.assign(count, {});
  model.sequence_groups[0].label = "default";
  for (size_t g = 1; g < count; ++g) {
    if (!automatic) model.sequence_groups[g].label = scene.game.sequence_groups[g].label;
    model.sequence_groups[g].name = group_file_name(base, g);
  }
}

} // namespace gb::compile

// Header part of the QC: file locations, model-wide values and bone-wide settings.
#include "exporters/qc/qc_text.h"

#include "core/hl_names.h"

#include <charconv>
#include <cstdio>
#include <cstdlib>

namespace gb::qcw {

std::string format_float(float value) {
  if (value == 0.0f) return "0"; // also -0: QC numbers go through atof, the sign is not kept
  char buffer[64];
  for (int precision = 6; precision <= 9; ++precision) {
    std::snprintf(buffer, sizeof buffer, "%.*g", precision, double(value));
    if (std::strtof(buffer, nullptr) == value) break;
  }
  return buffer;
}

std::string quote(const std::string& text) {
  std::string out = "\"";
  for (char c : text) out += c == '"' ? '\'' : c;
  return out + "\"";
}

namespace {

std::string vec(const glm::vec3& v) {
  return format_float(v.x) + " " + format_float(v.y) + " " + format_float(v.z);
}

} // namespace

void write_header(const FilePlan& plan, std::string& out) {
  const GameData& game = plan.scene.game;
  out += "// Written by goldbridge. Paths are relative to this file's folder.\n";
  if (!game.model_name.empty()) out += "$modelname " + quote(game.model_name) + "\n";
  out += "$cd " + quote(plan.cd) + "\n";
  out += "$cdtexture \"./\"\n";
  out += "$flags " + std::to_string(game.flags) + "\n";
  out += "$gamma " + format_float(game.gamma) + "\n";
  out += "$eyeposition " + vec(game.eye_position) + "\n";
  out += "$bbox " + vec(game.bbox_min) + " " + vec(game.bbox_max) + "\n";
  out += "$cbox " + vec(game.cbox_min) + " " + vec(game.cbox_max) + "\n";
  if (game.external_textures) out += "$externaltextures\n";
  if (game.clip_to_textures) out += "$cliptotextures\n";
  if (game.sequence_group_size_kib)
    out += "$sequencegroupsize " + std::to_string(game.sequence_group_size_kib) + "\n";
  for (const auto& bone : game.mirror_bones) out += "$mirrorbone " + quote(bone) + "\n";
  for (const auto& rename : game.renamed_bones)
    out += "$renamebone " + quote(rename.from) + " " + quote(rename.to) + "\n";
  if (!game.root_bone.empty()) out += "$root " + quote(game.root_bone) + "\n";
  for (const auto& [index, bone] : game.qc_pivots)
    out += "$pivot " + std::to_string(index) + " " + quote(bone) + "\n";
}

void write_links(const FilePlan& plan, std::string& out) {
  const GameData& game = plan.scene.game;
  for (size_t i = 0; i < game.attachments.size(); ++i)
    out += "$attachment " + std::to_string(i) + " " + quote(game.attachments[i].bone) + " " +
           vec(game.attachments[i].origin) + "\n";
  for (const auto& controller : game.controllers) {
    // RLOOP is not written: the reader derives it from the limits, as studiomdl does.
    std::string type;
    for (uint32_t bit = 1; bit < kMotionRLoop && type.empty(); bit <<= 1)
      if (controller.type & bit) type = motion_name(bit);
    if (type.empty()) continue;
    out += "$controller " + std::to_string(controller.channel) + " " + quote(controller.bone) +
           " " + type + " " + format_float(controller.start) + " " + format_float(controller.end) +
           "\n";
  }
  for (const auto& box : game.hitboxes)
    out += "$hbox " + std::to_string(box.group) + " " + quote(box.bone) + " " + vec(box.min) + " " +
           vec(box.max) + "\n";
  for (const auto& group : game.hit_groups)
    out += "$hgroup " + std::to_string(group.group) + " " + quote(group.bone) + "\n";
}

} // namespace gb::qcw

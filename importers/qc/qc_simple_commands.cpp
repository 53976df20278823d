// The one-line commands: paths, defaults, header values, links to bones, texture settings.
#include "core/hl_names.h"
#include "core/strings.h"
#include "importers/qc/qc_reader_state.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>

namespace gb::qc {

namespace {

using Handler = std::function<void(ReaderState&, QcTokenizer&, const QcToken&)>;

std::string text_on_line(QcTokenizer& in, const std::string& what) {
  return in.expect_on_line(what).text;
}

void cmd_cd(ReaderState& state, QcTokenizer& in, const QcToken& command) {
  std::string dir = text_on_line(in, "a folder");
  if (state.cd) warn(state, command, "second $cd (studiomdl allows one); it applies from here on");
  state.cd = dir;
}

void cmd_cdtexture(ReaderState& state, QcTokenizer& in, const QcToken&) {
  state.cdtextures.push_back(text_on_line(in, "a folder"));
  while (auto more = in.next_on_line()) state.cdtextures.push_back(more->text);
}

void cmd_origin(ReaderState& state, QcTokenizer& in, const QcToken&) {
  state.origin = vec3_on_line(state, in, "origin");
  if (auto rotate = in.next_on_line()) state.origin_rotate = to_float(state, *rotate);
}

void cmd_box(ReaderState& state, QcTokenizer& in, glm::vec3& min, glm::vec3& max) {
  min = vec3_on_line(state, in, "minimum");
  max = vec3_on_line(state, in, "maximum");
}

// studiomdl's looping-controller rule for rotations: the two limits name the same angle.
bool is_rotation_loop(uint32_t type, float start, float end) {
  if (!(type & (kMotionXR | kMotionYR | kMotionZR))) return false;
  auto wrap = [](float degrees) {
    double shifted = std::clamp(double(degrees) + 360.0, -2.0e9, 2.0e9);
    return int(shifted) % 360;
  };
  return wrap(start) == wrap(end);
}

void cmd_controller(ReaderState& state, QcTokenizer& in, const QcToken&) {
  QcToken channel = in.expect_on_line("a controller channel");
  Controller controller;
  controller.channel = equals_ignore_case(channel.text, "mouth") ? 4 : to_int(state, channel);
  controller.bone = text_on_line(in, "a bone name");
  QcToken type = in.expect_on_line("a motion type");
  controller.type = motion_flag(type.text);
  controller.start = float_on_line(state, in, "a start value");
  controller.end = float_on_line(state, in, "an end value");
  if (!controller.type) {
    warn(state, type, "controller type '" + type.text + "' is not a motion name; dropped");
    return;
  }
  if (is_rotation_loop(controller.type, controller.start, controller.end))
    controller.type |= kMotionRLoop;
  state.scene.game.controllers.push_back(controller);
}

void cmd_attachment(ReaderState& state, QcTokenizer& in, const QcToken&) {
  in.expect_on_line("an attachment index"); // studiomdl numbers attachments in QC order
  Attachment attachment;
  attachment.bone = text_on_line(in, "a bone name");
  attachment.origin = vec3_on_line(state, in, "attachment");
  in.skip_line(); // the two optional tokens are ignored
  state.scene.game.attachments.push_back(attachment);
}

void cmd_hbox(ReaderState& state, QcTokenizer& in, const QcToken&) {
  Hitbox box;
  box.group = int_on_line(state, in, "a hit group");
  box.bone = text_on_line(in, "a bone name");
  cmd_box(state, in, box.min, box.max);
  state.scene.game.hitboxes.push_back(box);
}

void cmd_hgroup(ReaderState& state, QcTokenizer& in, const QcToken&) {
  HitGroup group;
  group.group = int_on_line(state, in, "a hit group");
  group.bone = text_on_line(in, "a bone name");
  state.scene.game.hit_groups.push_back(group);
}

uint32_t render_mode_flag(const std::string& mode) {
  static const std::map<std::string, uint32_t> modes = {
      {"additive", kAdditive},     {"masked", kMasked}, {"flatshade", kFlatshade},
      {"fullbright", kFullbright}, {"chrome", kChrome}, {"nomips", kNoMips}};
  auto it = modes.find(to_lower_ascii(mode));
  return it == modes.end() ? 0 : it->second;
}

void cmd_texrendermode(ReaderState& state, QcTokenizer& in, const QcToken& command) {
  QcToken texture = in.expect_on_line("a texture name");
  QcToken mode = in.expect_on_line("a render mode");
  uint32_t flag = render_mode_flag(mode.text);
  int material = use_material(state, texture.text, MaterialOrigin{position_of(command), {}, {}});
  if (!flag) {
    warn(state, mode, "unknown render mode '" + mode.text + "'; ignored");
    return;
  }
  state.scene.materials[size_t(material)].flags |= flag;
}

void cmd_sequencegroup(ReaderState& state, QcTokenizer& in, const QcToken&) {
  state.scene.game.sequence_groups.push_back(SequenceGroup{text_on_line(in, "a label")});
  state.group = int(state.scene.game.sequence_groups.size()) - 1;
}

void cmd_texturegroup(ReaderState& state, QcTokenizer& in, const QcToken& command) {
  TextureGroup group;
  group.name = text_on_line(in, "a name");
  QcToken open = in.expect("{");
  if (open.text != "{")
    fail_at_line(open.file, open.line, open.column, "expected { after $texturegroup");
  MaterialOrigin origin{position_of(command), {}, {}};
  while (true) {
    QcToken token = in.expect("} closing $texturegroup");
    if (token.text == "}") break;
    if (token.text != "{")
      fail_at_line(token.file, token.line, token.column, "expected { or } in $texturegroup");
    std::vector<int> family;
    for (QcToken name = in.expect("}"); name.text != "}"; name = in.expect("}")) {
      if (name.text == "{")
        fail_at_line(name.file, name.line, name.column, "unexpected { inside a skin family");
      family.push_back(use_material(state, name.text, origin));
    }
    group.families.push_back(std::move(family));
  }
  state.scene.game.texture_groups.push_back(std::move(group));
}

const std::map<std::string, Handler>& handlers() {
  static const std::map<std::string, Handler> table = {
      {"$modelname",
       [](ReaderState& s, QcTokenizer& in, const QcToken&) {
         s.scene.game.model_name = text_on_line(in, "a model name");
       }},
      {"$cd", cmd_cd},
      {"$cdtexture", cmd_cdtexture},
      {"$cdtextures", cmd_cdtexture},
      {"$scale", [](ReaderState& s, QcTokenizer& in,
                    const QcToken&) { s.scale = float_on_line(s, in, "a scale"); }},
      {"$origin", cmd_origin},
      {"$eyeposition",
       [](ReaderState& s, QcTokenizer& in, const QcToken&) {
         s.scene.game.eye_position = vec3_on_line(s, in, "eye position");
       }},
      {"$bbox",
       [](ReaderState& s, QcTokenizer& in, const QcToken&) {
         cmd_box(s, in, s.scene.game.bbox_min, s.scene.game.bbox_max);
       }},
      {"$cbox",
       [](ReaderState& s, QcTokenizer& in, const QcToken&) {
         cmd_box(s, in, s.scene.game.cbox_min, s.scene.game.cbox_max);
       }},
      {"$flags", [](ReaderState& s, QcTokenizer& in,
                    const QcToken&) { s.scene.game.flags = int_on_line(s, in, "flags"); }},
      {"$gamma",
       [](ReaderState& s, QcTokenizer& in, const QcToken&) {
         s.scene.game.gamma = float_on_line(s, in, "a gamma value");
       }},
      {"$sequencegroup", cmd_sequencegroup},
      {"$sequencegroupsize",
       [](ReaderState& s, QcTokenizer& in, const QcToken&) {
         s.scene.game.sequence_group_size_kib = int_on_line(s, in, "a size in KiB");
       }},
      {"$controller", cmd_controller},
      {"$attachment", cmd_attachment},
      {"$hbox", cmd_hbox},
      {"$hgroup", cmd_hgroup},
      {"$texturegroup", cmd_texturegroup},
      {"$texrendermode", cmd_texrendermode},
      {"$externaltextures",
       [](ReaderState& s, QcTokenizer&, const QcToken&) { s.scene.game.external_textures = true; }},
      {"$cliptotextures",
       [](ReaderState& s, QcTokenizer&, const QcToken&) { s.scene.game.clip_to_textures = true; }},
      {"$mirrorbone",
       [](ReaderState& s, QcTokenizer& in, const QcToken&) {
         s.scene.game.mirror_bones.push_back(text_on_line(in, "a bone name"));
       }},
      {"$renamebone",
       [](ReaderState& s, QcTokenizer& in, const QcToken&) {
         BoneRename rename;
         rename.from = text_on_line(in, "a bone name");
         rename.to = text_on_line(in, "the new bone name");
         s.scene.game.renamed_bones.push_back(rename);
       }},
      {"$root", [](ReaderState& s, QcTokenizer& in,
                   const QcToken&) { s.scene.game.root_bone = text_on_line(in, "a bone name"); }},
      {"$pivot",
       [](ReaderState& s, QcTokenizer& in, const QcToken&) {
         int index = int_on_line(s, in, "a pivot index");
         s.scene.game.qc_pivots.emplace_back(index, text_on_line(in, "a bone name"));
       }},
  };
  return table;
}

} // namespace

bool read_simple_command(ReaderState& state, QcTokenizer& in, const QcToken& command) {
  auto it = handlers().find(to_lower_ascii(command.text));
  if (it == handlers().end()) return false;
  // Tokens left on the line are skipped by the command loop, as studiomdl skips them.
  it->second(state, in, command);
  return true;
}

} // namespace gb::qc

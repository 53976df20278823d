// mdl_to_scene: animations and game data. Sequence frames of root bones carry studiomdl's +90
// degree turn about Z (coordinates.md §4); they are turned back so animations share the SMD
// frame of the bone defaults and meshes.
#include "core/error.h"
#include "core/hl_names.h"
#include "core/math.h"
#include "formats/mdl/pose.h"
#include "importers/mdl/mdl_to_scene_parts.h"

#include <numbers>

namespace gb::mdl_scene {

namespace {

// Poses held at once over all animations (24 bytes each): bounded so that a file claiming
// huge frame counts cannot exhaust memory.
constexpr size_t kMaxScenePoses = size_t(16) << 20;

std::string bone_name(const compiled::Model& model, int bone) {
  return bone >= 0 && size_t(bone) < model.bones.size() ? model.bones[size_t(bone)].name : "";
}

// Engine frame -> SMD frame for a root bone: position (x, y, z) -> (y, -x, z), rz - 90 deg.
BonePose unturn(const BonePose& pose) {
  BonePose out = pose;
  out.position = glm::vec3(pose.position.y, -pose.position.x, pose.position.z);
  out.rotation.z = wrap_angle(pose.rotation.z - float(std::numbers::pi / 2));
  return out;
}

Animation blend_animation(const compiled::Model& model, size_t s, size_t b) {
  const compiled::Sequence& seq = model.sequences[s];
  Animation anim;
  anim.name = seq.blends.size() > 1 ? seq.name + "_blend" + std::to_string(b) : seq.name;
  anim.fps = seq.fps;
  anim.bone_count = int(model.bones.size());
  anim.bone_present.assign(model.bones.size(), 1);
  anim.poses = mdl::sequence_frames(model, int(s), int(b));
  for (size_t bone = 0; bone < model.bones.size(); ++bone) {
    // Every root is turned back, also one without animation data (absent from its SMD, so
    // the engine shows it at its unturned default): in the SMD frame that default is turned
    // by -90 degrees, and recompiling turns it back to exactly the stored pose.
    if (model.bones[bone].parent >= 0) continue;
    for (int f = 0; f < seq.frame_count; ++f)
      anim.pose(f, int(bone)) = unturn(anim.pose(f, int(bone)));
  }
  return anim;
}

Sequence scene_sequence(const compiled::Sequence& seq, std::vector<int> blends) {
  Sequence out;
  out.name = seq.name;
  out.blends = std::move(blends);
  out.fps = seq.fps;
  out.loop = (seq.flags & 1) != 0;
  out.motion = seq.motion_type;
  out.activity = seq.activity;
  out.activity_name = activity_name(seq.activity); // empty outside the SDK table
  out.activity_weight = seq.activity_weight;
  out.linear_movement = seq.linear_movement;
  for (const compiled::Event& e : seq.events)
    out.events.push_back(Event{e.frame, e.event, e.options});
  for (size_t i = 0; i < seq.pivots.size(); ++i)
    out.pivots.push_back(Pivot{int(i), seq.pivots[i].start, seq.pivots[i].end});
  for (size_t a = 0; a < 2; ++a)
    out.blend_axes[a] =
        BlendAxis{uint32_t(seq.blend_type[a]), seq.blend_start[a], seq.blend_end[a]};
  out.frame_start = 0;
  out.frame_end = seq.frame_count - 1;
  out.entry_node = seq.entry_node;
  out.exit_node = seq.exit_node;
  out.reversible = (seq.node_flags & 1) != 0;
  out.group = seq.group;
  return out;
}

void add_sequences(const compiled::Model& model, Scene& scene) {
  size_t poses = 0;
  for (const compiled::Sequence& seq : model.sequences)
    poses +=
        seq.blends.size() * size_t(seq.frame_count < 0 ? 0 : seq.frame_count) * model.bones.size();
  if (poses > kMaxScenePoses)
    fail_in_file(model.name, std::to_string(poses) + " bone poses in all animations, more than " +
                                 std::to_string(kMaxScenePoses) + " this converter holds");
  for (size_t s = 0; s < model.sequences.size(); ++s) {
    std::vector<int> blends;
    for (size_t b = 0; b < model.sequences[s].blends.size(); ++b) {
      blends.push_back(int(scene.animations.size()));
      scene.animations.push_back(blend_animation(model, s, b));
    }
    scene.game.sequences.push_back(scene_sequence(model.sequences[s], std::move(blends)));
  }
  if (!model.sequence_groups.empty()) {
    scene.game.sequence_groups.clear();
    for (const compiled::SequenceGroup& g : model.sequence_groups)
      scene.game.sequence_groups.push_back(SequenceGroup{g.label});
  }
}

void add_links(const compiled::Model& model, Scene& scene) {
  for (const compiled::Controller& c : model.controllers)
    scene.game.controllers.push_back(
        Controller{c.index, bone_name(model, c.bone), c.type, c.start, c.end});
  for (const compiled::Attachment& a : model.attachments)
    scene.game.attachments.push_back(Attachment{a.name, bone_name(model, a.bone), a.origin});
  for (const compiled::Hitbox& h : model.hitboxes)
    scene.game.hitboxes.push_back(Hitbox{h.group, bone_name(model, h.bone), h.min, h.max});
}

} // namespace

void add_game_data(const compiled::Model& model, Scene& scene) {
  add_sequences(model, scene);
  add_links(model, scene);
  GameData& game = scene.game;
  game.model_name = model.name;
  // Stored as (-y, x, z) of the QC value (studiomdl-behaviour.md §4): turned back.
  game.eye_position = glm::vec3(model.eye_position.y, -model.eye_position.x, model.eye_position.z);
  game.bbox_min = model.min;
  game.bbox_max = model.max;
  game.cbox_min = model.bbmin;
  game.cbox_max = model.bbmax;
  game.flags = model.flags;
  game.external_textures = model.external_textures;
}

} // namespace gb::mdl_scene

// Half-Life game data as glTF extras. Values are the caller's scene values (model units; the
// axes scene.h gives: SMD axes for eye position and origins, engine axes for bbox/cbox and
// linear movement, bone-local for attachments and hitboxes), so an importer gets back exactly
// what was exported. Written as text (gltf_json_writer.h): a model has ~100 sequences.
#include "exporters/gltf/gltf_steps.h"

namespace gb::gltf {
namespace {

void vec(JsonWriter& w, std::string_view name, const glm::vec3& v) {
  w.key(name);
  w.begin_array();
  w.value(v.x), w.value(v.y), w.value(v.z);
  w.end_array();
}

// "name": [{...}, ...], one object per item, its members written by `members`.
template <typename Items, typename Members>
void objects(JsonWriter& w, std::string_view name, const Items& items, Members members) {
  w.key(name);
  w.begin_array();
  for (const auto& item : items) {
    w.begin_object();
    members(item);
    w.end_object();
  }
  w.end_array();
}

void int_list(JsonWriter& w, const std::vector<int>& values) {
  w.begin_array();
  for (int v : values) w.value(v);
  w.end_array();
}

void body_parts(JsonWriter& w, const std::vector<BodyPart>& parts) {
  objects(w, "body_parts", parts, [&](const BodyPart& part) {
    w.member("name", part.name);
    objects(w, "models", part.models, [&](const BodyModel& m) {
      w.member("name", m.name), w.member("mesh", m.mesh), w.member("reverse", m.reverse);
      w.member("scale", m.scale);
    });
  });
}

void texture_groups(JsonWriter& w, const std::vector<TextureGroup>& groups) {
  objects(w, "texture_groups", groups, [&](const TextureGroup& g) {
    w.member("name", g.name);
    w.key("families");
    w.begin_array();
    for (const std::vector<int>& family : g.families) int_list(w, family);
    w.end_array();
  });
}

void bone_data(JsonWriter& w, const GameData& game) {
  objects(w, "controllers", game.controllers, [&](const Controller& c) {
    w.member("channel", c.channel), w.member("bone", c.bone), w.member("type", c.type);
    w.member("start", c.start), w.member("end", c.end);
  });
  objects(w, "attachments", game.attachments, [&](const Attachment& a) {
    w.member("name", a.name), w.member("bone", a.bone), vec(w, "origin", a.origin);
  });
  objects(w, "hitboxes", game.hitboxes, [&](const Hitbox& h) {
    w.member("group", h.group), w.member("bone", h.bone);
    vec(w, "min", h.min), vec(w, "max", h.max);
  });
  objects(w, "hit_groups", game.hit_groups,
          [&](const HitGroup& h) { w.member("group", h.group), w.member("bone", h.bone); });
}

void qc_leftovers(JsonWriter& w, const GameData& game) {
  w.key("mirror_bones");
  w.begin_array();
  for (const std::string& bone : game.mirror_bones) w.value(bone);
  w.end_array();
  objects(w, "renamed_bones", game.renamed_bones,
          [&](const BoneRename& r) { w.member("from", r.from), w.member("to", r.to); });
  w.member("root_bone", game.root_bone);
  objects(w, "qc_pivots", game.qc_pivots, [&](const std::pair<int, std::string>& p) {
    w.member("index", p.first), w.member("name", p.second);
  });
}

void box(JsonWriter& w, std::string_view name, const glm::vec3& min, const glm::vec3& max) {
  w.key(name);
  w.begin_object();
  vec(w, "min", min), vec(w, "max", max);
  w.end_object();
}

} // namespace

void sequence_members(JsonWriter& w, const Sequence& s, int index, int blend) {
  w.member("sequence", s.name);
  w.member("sequence_index", index);
  if (blend >= 0) w.member("blend", blend);
  w.member("blends", s.blends.size());
  w.member("fps", s.fps);
  w.member("loop", s.loop);
  w.member("motion", s.motion);
  vec(w, "linear_movement", s.linear_movement);
  w.member("activity", s.activity_name);
  w.member("activity_number", s.activity);
  w.member("activity_weight", s.activity_weight);
  objects(w, "events", s.events, [&](const Event& e) {
    w.member("frame", e.frame), w.member("event", e.event), w.member("options", e.options);
  });
  objects(w, "pivots", s.pivots, [&](const Pivot& p) {
    w.member("index", p.index), w.member("start", p.start), w.member("end", p.end);
  });
  objects(w, "blend_axes", s.blend_axes, [&](const BlendAxis& a) {
    w.member("type", a.type), w.member("start", a.start), w.member("end", a.end);
  });
  w.member("frame_start", s.frame_start);
  w.member("frame_end", s.frame_end);
  vec(w, "origin", s.origin);
  w.member("rotate_degrees", s.rotate_degrees);
  w.member("scale", s.scale);
  w.member("entry_node", s.entry_node);
  w.member("exit_node", s.exit_node);
  w.member("reversible", s.reversible);
  w.member("group", s.group);
}

Json exact_texture_extras(const Image& image) {
  if (image.format != PixelFormat::Indexed8) return nullptr;
  static const char* const kHex = "0123456789abcdef";
  std::string palette;
  for (uint8_t byte : image.palette) palette += {kHex[byte >> 4], kHex[byte & 15]};
  Json texture = Json::object();
  texture["exact_8bit"] = true;
  texture["palette_colors"] = image.palette_colors;
  texture["palette"] = palette; // 256 RGB triples, hex
  Json extras = Json::object();
  extras["goldbridge_texture"] = std::move(texture);
  return extras;
}

void game_data_extras(JsonWriter& w, const Scene& source, double metres_per_unit) {
  const GameData& game = source.game;
  w.begin_object();
  w.member("units", "Half-Life model units; eye_position and origins in SMD axes, bbox/cbox and "
                    "linear_movement in engine axes, attachments and hitboxes bone-local");
  w.member("metres_per_unit", metres_per_unit);
  w.member("model_name", game.model_name);
  w.member("flags", game.flags);
  vec(w, "eye_position", game.eye_position);
  box(w, "bbox", game.bbox_min, game.bbox_max);
  box(w, "cbox", game.cbox_min, game.cbox_max);
  w.member("gamma", game.gamma);
  w.member("external_textures", game.external_textures);
  w.member("clip_to_textures", game.clip_to_textures);
  w.member("sequence_group_size_kib", game.sequence_group_size_kib);
  w.key("sequence_groups");
  w.begin_array();
  for (const SequenceGroup& g : game.sequence_groups) w.value(g.label);
  w.end_array();
  w.key("sequences");
  w.begin_array();
  for (size_t s = 0; s < game.sequences.size(); ++s) {
    w.begin_object();
    sequence_members(w, game.sequences[s], int(s), -1);
    w.key("animations");
    int_list(w, game.sequences[s].blends);
    w.end_object();
  }
  w.end_array();
  body_parts(w, game.body_parts);
  texture_groups(w, game.texture_groups);
  bone_data(w, game);
  qc_leftovers(w, game);
  w.end_object();
}

} // namespace gb::gltf

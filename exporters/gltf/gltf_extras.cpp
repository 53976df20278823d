// Half-Life game data as glTF extras. Values are the caller's scene values (model units; the
// axes scene.h gives: SMD axes for eye position and origins, engine axes for bbox/cbox and
// linear movement, bone-local for attachments and hitboxes), so an importer gets back exactly
// what was exported.
#include "exporters/gltf/gltf_steps.h"

namespace gb::gltf {
namespace {

Json vec(const glm::vec3& v) {
  return {v.x, v.y, v.z};
}

Json events_json(const std::vector<Event>& events) {
  Json list = Json::array();
  for (const Event& e : events)
    list.push_back({{"frame", e.frame}, {"event", e.event}, {"options", e.options}});
  return list;
}

Json pivots_json(const std::vector<Pivot>& pivots) {
  Json list = Json::array();
  for (const Pivot& p : pivots)
    list.push_back({{"index", p.index}, {"start", p.start}, {"end", p.end}});
  return list;
}

Json blend_axes_json(const std::array<BlendAxis, 2>& axes) {
  Json list = Json::array();
  for (const BlendAxis& a : axes)
    list.push_back({{"type", a.type}, {"start", a.start}, {"end", a.end}});
  return list;
}

Json body_parts_json(const std::vector<BodyPart>& parts) {
  Json list = Json::array();
  for (const BodyPart& part : parts) {
    Json models = Json::array();
    for (const BodyModel& m : part.models)
      models.push_back(
          {{"name", m.name}, {"mesh", m.mesh}, {"reverse", m.reverse}, {"scale", m.scale}});
    list.push_back({{"name", part.name}, {"models", std::move(models)}});
  }
  return list;
}

Json texture_groups_json(const std::vector<TextureGroup>& groups) {
  Json list = Json::array();
  for (const TextureGroup& g : groups) list.push_back({{"name", g.name}, {"families", g.families}});
  return list;
}

Json bone_data_json(const GameData& game) {
  Json controllers = Json::array(), attachments = Json::array(), hitboxes = Json::array(),
       hit_groups = Json::array();
  for (const Controller& c : game.controllers)
    controllers.push_back({{"channel", c.channel},
                           {"bone", c.bone},
                           {"type", c.type},
                           {"start", c.start},
                           {"end", c.end}});
  for (const Attachment& a : game.attachments)
    attachments.push_back({{"name", a.name}, {"bone", a.bone}, {"origin", vec(a.origin)}});
  for (const Hitbox& h : game.hitboxes)
    hitboxes.push_back(
        {{"group", h.group}, {"bone", h.bone}, {"min", vec(h.min)}, {"max", vec(h.max)}});
  for (const HitGroup& h : game.hit_groups)
    hit_groups.push_back({{"group", h.group}, {"bone", h.bone}});
  return {{"controllers", std::move(controllers)},
          {"attachments", std::move(attachments)},
          {"hitboxes", std::move(hitboxes)},
          {"hit_groups", std::move(hit_groups)}};
}

Json qc_leftovers_json(const GameData& game) {
  Json renamed = Json::array(), pivots = Json::array();
  for (const BoneRename& r : game.renamed_bones)
    renamed.push_back({{"from", r.from}, {"to", r.to}});
  for (const auto& [index, name] : game.qc_pivots)
    pivots.push_back({{"index", index}, {"name", name}});
  return {{"mirror_bones", game.mirror_bones},
          {"renamed_bones", std::move(renamed)},
          {"root_bone", game.root_bone},
          {"qc_pivots", std::move(pivots)}};
}

} // namespace

Json sequence_extras(const Sequence& s, int index, int blend) {
  Json json = Json::object();
  json["sequence"] = s.name;
  json["sequence_index"] = index;
  json["blend"] = blend;
  json["blends"] = s.blends.size();
  json["fps"] = s.fps;
  json["loop"] = s.loop;
  json["motion"] = s.motion;
  json["linear_movement"] = vec(s.linear_movement);
  json["activity"] = s.activity_name;
  json["activity_number"] = s.activity;
  json["activity_weight"] = s.activity_weight;
  json["events"] = events_json(s.events);
  json["pivots"] = pivots_json(s.pivots);
  json["blend_axes"] = blend_axes_json(s.blend_axes);
  json["frame_start"] = s.frame_start;
  json["frame_end"] = s.frame_end;
  json["origin"] = vec(s.origin);
  json["rotate_degrees"] = s.rotate_degrees;
  json["scale"] = s.scale;
  json["entry_node"] = s.entry_node;
  json["exit_node"] = s.exit_node;
  json["reversible"] = s.reversible;
  json["group"] = s.group;
  return json;
}

Json game_data_extras(const Scene& source) {
  const GameData& game = source.game;
  Json json = Json::object();
  json["units"] = "Half-Life model units; eye_position and origins in SMD axes, bbox/cbox and "
                  "linear_movement in engine axes, attachments and hitboxes bone-local";
  json["metres_per_unit"] = source.coordinates.metres_per_unit;
  json["model_name"] = game.model_name;
  json["flags"] = game.flags;
  json["eye_position"] = vec(game.eye_position);
  json["bbox"] = {{"min", vec(game.bbox_min)}, {"max", vec(game.bbox_max)}};
  json["cbox"] = {{"min", vec(game.cbox_min)}, {"max", vec(game.cbox_max)}};
  json["gamma"] = game.gamma;
  json["external_textures"] = game.external_textures;
  json["clip_to_textures"] = game.clip_to_textures;
  json["sequence_group_size_kib"] = game.sequence_group_size_kib;
  Json groups = Json::array();
  for (const SequenceGroup& g : game.sequence_groups) groups.push_back(g.label);
  json["sequence_groups"] = std::move(groups);
  Json sequences = Json::array();
  for (size_t s = 0; s < game.sequences.size(); ++s) {
    Json seq = sequence_extras(game.sequences[s], int(s), 0);
    seq.erase("blend");
    seq["animations"] = game.sequences[s].blends;
    sequences.push_back(std::move(seq));
  }
  json["sequences"] = std::move(sequences);
  json["body_parts"] = body_parts_json(game.body_parts);
  json["texture_groups"] = texture_groups_json(game.texture_groups);
  json.update(bone_data_json(game));
  json.update(qc_leftovers_json(game));
  return json;
}

} // namespace gb::gltf

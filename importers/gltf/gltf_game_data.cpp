// Half-Life game data that our glTF writer stores as extras (exporters/gltf/gltf_extras.cpp),
// read back: GameData from scene extras, animation names and rates, submodel meshes, and the
// linear movement the writer added to root bones taken out again. The writer keeps the scene's
// own values (model units, SMD/engine axes); they are converted here into this scene's frame,
// so that the caller's convert_coordinates gives them back unchanged.
#include "core/coordinates.h"
#include "importers/gltf/gltf_internal.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <map>

namespace gb::gltf_in {
namespace {

using Json = nlohmann::json;

Json parse(const std::string& text) {
  if (text.empty()) return Json::object();
  Json json = Json::parse(text, nullptr, false);
  return json.is_object() ? json : Json::object();
}

template <typename T> T get(const Json& json, const char* key, T fallback) {
  if (!json.is_object() || !json.contains(key)) return fallback;
  try {
    return json[key].get<T>();
  } catch (const Json::exception&) {
    return fallback;
  }
}

glm::vec3 vec(const Json& json, const char* key) {
  const std::vector<float> v = get(json, key, std::vector<float>{});
  return v.size() == 3 ? glm::vec3(v[0], v[1], v[2]) : glm::vec3(0.0f);
}

const Json& list(const Json& json, const char* key) {
  static const Json empty = Json::array();
  return json.is_object() && json.contains(key) && json[key].is_array() ? json[key] : empty;
}

Sequence sequence_of(const Json& j) {
  Sequence s;
  s.name = get(j, "sequence", std::string());
  s.fps = get(j, "fps", 30.0f);
  s.loop = get(j, "loop", false);
  s.motion = get(j, "motion", 0u);
  s.linear_movement = vec(j, "linear_movement");
  s.activity_name = get(j, "activity", std::string());
  s.activity = get(j, "activity_number", 0);
  s.activity_weight = get(j, "activity_weight", 0);
  for (const Json& e : list(j, "events"))
    s.events.push_back({get(e, "frame", 0), get(e, "event", 0), get(e, "options", std::string())});
  for (const Json& p : list(j, "pivots"))
    s.pivots.push_back({get(p, "index", 0), get(p, "start", 0), get(p, "end", 0)});
  const Json& axes = list(j, "blend_axes");
  for (size_t a = 0; a < 2 && a < axes.size(); ++a)
    s.blend_axes[a] = {get(axes[a], "type", 0u), get(axes[a], "start", 0.0f),
                       get(axes[a], "end", 1.0f)};
  s.frame_start = get(j, "frame_start", 0);
  s.frame_end = get(j, "frame_end", 2047);
  s.origin = vec(j, "origin");
  s.rotate_degrees = get(j, "rotate_degrees", 0.0f);
  s.scale = get(j, "scale", 1.0f);
  s.entry_node = get(j, "entry_node", 0);
  s.exit_node = get(j, "exit_node", 0);
  s.reversible = get(j, "reversible", false);
  s.group = get(j, "group", 0);
  return s;
}

void read_bone_data(const Json& j, GameData& game) {
  for (const Json& c : list(j, "controllers"))
    game.controllers.push_back({get(c, "channel", 0), get(c, "bone", std::string()),
                                get(c, "type", 0u), get(c, "start", 0.0f), get(c, "end", 0.0f)});
  for (const Json& a : list(j, "attachments"))
    game.attachments.push_back(
        {get(a, "name", std::string()), get(a, "bone", std::string()), vec(a, "origin")});
  for (const Json& h : list(j, "hitboxes"))
    game.hitboxes.push_back(
        {get(h, "group", 0), get(h, "bone", std::string()), vec(h, "min"), vec(h, "max")});
  for (const Json& h : list(j, "hit_groups"))
    game.hit_groups.push_back({get(h, "group", 0), get(h, "bone", std::string())});
  game.mirror_bones = get(j, "mirror_bones", std::vector<std::string>{});
  for (const Json& r : list(j, "renamed_bones"))
    game.renamed_bones.push_back({get(r, "from", std::string()), get(r, "to", std::string())});
  game.root_bone = get(j, "root_bone", std::string());
  for (const Json& p : list(j, "qc_pivots"))
    game.qc_pivots.emplace_back(get(p, "index", 0), get(p, "name", std::string()));
}

GameData game_of(const Json& j) {
  GameData game;
  game.model_name = get(j, "model_name", std::string());
  game.flags = get(j, "flags", 0);
  game.eye_position = vec(j, "eye_position");
  const Json bbox = get(j, "bbox", Json::object()), cbox = get(j, "cbox", Json::object());
  game.bbox_min = vec(bbox, "min");
  game.bbox_max = vec(bbox, "max");
  game.cbox_min = vec(cbox, "min");
  game.cbox_max = vec(cbox, "max");
  game.gamma = get(j, "gamma", 1.8f);
  game.external_textures = get(j, "external_textures", false);
  game.clip_to_textures = get(j, "clip_to_textures", false);
  game.sequence_group_size_kib = get(j, "sequence_group_size_kib", 0);
  const auto labels = get(j, "sequence_groups", std::vector<std::string>{"default"});
  game.sequence_groups.clear();
  for (const std::string& label : labels) game.sequence_groups.push_back({label});
  for (const Json& s : list(j, "sequences")) game.sequences.push_back(sequence_of(s));
  for (const Json& p : list(j, "body_parts")) {
    BodyPart part{get(p, "name", std::string()), {}};
    for (const Json& m : list(p, "models"))
      part.models.push_back(
          {get(m, "name", std::string()), -1, get(m, "reverse", false), get(m, "scale", 1.0f)});
    game.body_parts.push_back(std::move(part));
  }
  for (const Json& g : list(j, "texture_groups"))
    game.texture_groups.push_back(
        {get(g, "name", std::string()), get(g, "families", std::vector<std::vector<int>>{})});
  read_bone_data(j, game);
  return game;
}

const Json& animation_extras(const Context& ctx, size_t a, std::vector<Json>& cache) {
  if (cache.empty())
    for (const tinygltf::Animation& animation : ctx.model.animations)
      cache.push_back(parse(animation.extras_json_string));
  return cache[a];
}

// Sequence blends point at the glTF animations the writer made for them.
void link_blends(const Context& ctx, const std::vector<int>& animation_of_gltf, GameData& game) {
  std::vector<Json> cache;
  for (size_t s = 0; s < game.sequences.size(); ++s)
    for (size_t a = 0; a < ctx.model.animations.size(); ++a) {
      const Json& extras = animation_extras(ctx, a, cache);
      if (get(extras, "sequence_index", -1) != int(s) || animation_of_gltf[a] < 0) continue;
      const size_t blend = size_t(std::max(0, get(extras, "blend", 0)));
      auto& blends = game.sequences[s].blends;
      if (blends.size() <= blend) blends.resize(blend + 1, -1);
      blends[blend] = animation_of_gltf[a];
    }
  for (Sequence& s : game.sequences) std::erase(s.blends, -1);
}

// The writer added each sequence's travel to the root bones, from none at the first frame to
// all of it at the last (exporters/gltf/gltf_animations.cpp); take it out again.
void remove_travel(const Json& extras, double metres_per_unit, Animation& animation,
                   const std::vector<Bone>& bones) {
  if (!get(extras, "restored_linear_movement", false)) return;
  glm::vec3 e = vec(extras, "linear_movement");
  const uint32_t motion = get(extras, "motion", 0u);
  if (!(motion & kMotionLX)) e.x = 0.0f;
  if (!(motion & kMotionLY)) e.y = 0.0f;
  if (!(motion & kMotionLZ)) e.z = 0.0f;
  const glm::vec3 smd{e.y, -e.x, e.z}; // engine axes -> SMD axes
  const glm::vec3 travel = basis_change(UpAxis::Z, UpAxis::Y) * smd * float(metres_per_unit);
  const int frames = animation.frame_count();
  for (int f = 0; f < frames && frames > 1; ++f)
    for (size_t b = 0; b < bones.size(); ++b)
      if (bones[b].parent < 0)
        animation.pose(f, int(b)).position -= travel * (float(f) / float(frames - 1));
}

void restore_animations(const Context& ctx, const std::vector<int>& animation_of_gltf,
                        double metres_per_unit, Scene& scene) {
  std::vector<Json> cache;
  for (size_t a = 0; a < ctx.model.animations.size(); ++a) {
    if (animation_of_gltf[a] < 0) continue;
    const Json& extras = animation_extras(ctx, a, cache);
    Animation& animation = scene.animations[size_t(animation_of_gltf[a])];
    animation.name = get(extras, "animation", animation.name);
    remove_travel(extras, metres_per_unit, animation, scene.bones);
  }
}

void link_meshes(const Context& ctx, const std::vector<int>& mesh_of_node, GameData& game) {
  for (size_t n = 0; n < ctx.model.nodes.size(); ++n) {
    const Json extras = parse(ctx.model.nodes[n].extras_json_string);
    const int part = get(extras, "bodypart", -1), index = get(extras, "index", -1);
    if (part < 0 || size_t(part) >= game.body_parts.size() || index < 0 ||
        size_t(index) >= game.body_parts[size_t(part)].models.size())
      continue;
    game.body_parts[size_t(part)].models[size_t(index)].mesh = mesh_of_node[n];
  }
}

const tinygltf::Scene* default_scene(const Context& ctx) {
  const auto& scenes = ctx.model.scenes;
  if (scenes.empty()) return nullptr;
  const int s = ctx.model.defaultScene;
  return s >= 0 && size_t(s) < scenes.size() ? &scenes[size_t(s)] : &scenes[0];
}

} // namespace

void restore_exact_texture(Context& ctx, const tinygltf::Image& source, size_t index,
                           Image& image) {
  const Json extras = parse(source.extras_json_string);
  const Json texture = get(extras, "goldbridge_texture", Json::object());
  const std::string hex = get(texture, "palette", std::string());
  if (!get(texture, "exact_8bit", false) || image.format != PixelFormat::Rgba8) return;
  const bool hex_bytes =
      hex.size() == 768 * 2 && hex.find_first_not_of("0123456789abcdef") == std::string::npos;
  if (!hex_bytes) {
    ctx.warn("image " + std::to_string(index) + " (" + image.name +
             "): extras.goldbridge_texture.palette is not 768 hex bytes; texture re-quantised");
    return;
  }
  auto nibble = [&](size_t i) { return hex[i] <= '9' ? hex[i] - '0' : hex[i] - 'a' + 10; };
  std::array<uint8_t, 768> palette{};
  for (size_t i = 0; i < palette.size(); ++i)
    palette[i] = uint8_t(nibble(i * 2) << 4 | nibble(i * 2 + 1));
  // Each texel back to the first palette entry of its colour; a transparent one is index 255
  // (the masked rule the writer's tRNS chunk expressed).
  std::map<uint32_t, uint8_t> index_of;
  for (int c = 255; c >= 0; --c)
    index_of[uint32_t(palette[size_t(c) * 3]) << 16 | uint32_t(palette[size_t(c) * 3 + 1]) << 8 |
             palette[size_t(c) * 3 + 2]] = uint8_t(c);
  std::vector<uint8_t> indices(image.pixels.size() / 4);
  for (size_t p = 0; p < indices.size(); ++p) {
    const uint8_t* rgba = &image.pixels[p * 4];
    if (rgba[3] < 128) {
      indices[p] = 255;
      continue;
    }
    const auto found = index_of.find(uint32_t(rgba[0]) << 16 | uint32_t(rgba[1]) << 8 | rgba[2]);
    if (found == index_of.end()) {
      ctx.warn("image " + std::to_string(index) + " (" + image.name +
               "): a texel is not in its exact 8-bit palette; texture re-quantised");
      return;
    }
    indices[p] = found->second;
  }
  image.format = PixelFormat::Indexed8;
  image.pixels = std::move(indices);
  image.palette = palette;
  image.palette_colors = std::clamp(get(texture, "palette_colors", 256), 1, 256);
}

std::vector<float> animation_rates(const Context& ctx, float fallback) {
  std::vector<float> rates;
  for (const tinygltf::Animation& animation : ctx.model.animations) {
    const float fps = get(parse(animation.extras_json_string), "fps", fallback);
    rates.push_back(fps > 0.0f && fps <= 1000.0f ? fps : fallback);
  }
  return rates;
}

void restore_game_data(Context& ctx, const std::vector<int>& mesh_of_node,
                       const std::vector<int>& animation_of_gltf, Scene& scene) {
  const tinygltf::Scene* source = default_scene(ctx);
  if (!source) return;
  const Json extras = parse(source->extras_json_string);
  if (!extras.contains("goldbridge") || !extras["goldbridge"].is_object()) return;
  const Json& j = extras["goldbridge"];
  const double metres_per_unit = get(j, "metres_per_unit", 0.0254);
  if (!(metres_per_unit > 0.0)) ctx.fail("extras.goldbridge.metres_per_unit is not positive");
  Scene holder; // GameData in the writer's frame, converted into ours
  holder.coordinates = {UpAxis::Z, metres_per_unit};
  holder.game = game_of(j);
  convert_coordinates(holder, scene.coordinates);
  scene.game = std::move(holder.game);
  link_blends(ctx, animation_of_gltf, scene.game);
  link_meshes(ctx, mesh_of_node, scene.game);
  restore_animations(ctx, animation_of_gltf, metres_per_unit, scene);
}

} // namespace gb::gltf_in

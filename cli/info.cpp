#include "cli/info.h"

#include "cli/info_preflight.h"
#include "cli/load_scene.h"
#include "core/strings.h"

#include <algorithm>

namespace gb::cli {

using Json = nlohmann::ordered_json;

// Frames a sequence plays: blend 0's frames whose SMD time lies in the sequence's range.
static int sequence_frames(const Scene& scene, const Sequence& sequence) {
  if (sequence.blends.empty()) return 0;
  int index = sequence.blends.front();
  if (index < 0 || size_t(index) >= scene.animations.size()) return 0;
  const Animation& animation = scene.animations[size_t(index)];
  int first = std::max(animation.first_frame, sequence.frame_start);
  int last = std::min(animation.first_frame + animation.frame_count() - 1, sequence.frame_end);
  return std::max(0, last - first + 1);
}

static Json material_flags(uint32_t flags) {
  Json names = Json::array();
  if (flags & kChrome) names.push_back("chrome");
  if (flags & kFlatshade) names.push_back("flatshade");
  if (flags & kFullbright) names.push_back("fullbright");
  if (flags & kNoMips) names.push_back("nomips");
  if (flags & kAdditive) names.push_back("additive");
  if (flags & kMasked) names.push_back("masked");
  return names;
}

static Json describe_textures(const Scene& scene) {
  Json textures = Json::array();
  for (const Material& material : scene.materials) {
    Json texture = {{"name", material.name}, {"flags", material_flags(material.flags)}};
    if (material.image >= 0 && size_t(material.image) < scene.images.size()) {
      const Image& image = scene.images[size_t(material.image)];
      texture["width"] = image.width;
      texture["height"] = image.height;
      texture["format"] = image.format == PixelFormat::Indexed8 ? "indexed8" : "rgba8";
    }
    textures.push_back(texture);
  }
  return textures;
}

static Json describe_sequences(const Scene& scene) {
  Json sequences = Json::array();
  for (const Sequence& sequence : scene.game.sequences) {
    Json entry = {{"name", sequence.name}, {"frames", sequence_frames(scene, sequence)},
                  {"fps", sequence.fps},   {"blends", sequence.blends.size()},
                  {"loop", sequence.loop}, {"events", sequence.events.size()}};
    if (!sequence.activity_name.empty()) {
      entry["activity"] = sequence.activity_name;
      entry["activity_weight"] = sequence.activity_weight;
    }
    sequences.push_back(entry);
  }
  return sequences;
}

static Json describe_body_parts(const Scene& scene) {
  Json parts = Json::array();
  for (const BodyPart& part : scene.game.body_parts) {
    Json models = Json::array();
    for (const BodyModel& model : part.models)
      models.push_back(model.mesh < 0 ? "blank" : model.name);
    parts.push_back({{"name", part.name}, {"models", models}});
  }
  return parts;
}

static Json describe_geometry(const Scene& scene) {
  Json meshes = Json::array();
  for (const Mesh& mesh : scene.meshes)
    meshes.push_back({{"name", mesh.name}, {"triangles", mesh.triangles.size()}});
  return meshes;
}

static Json describe_animations(const Scene& scene) {
  Json animations = Json::array();
  for (const Animation& animation : scene.animations)
    animations.push_back({{"name", animation.name},
                          {"frames", animation.frame_count()},
                          {"first_frame", animation.first_frame},
                          {"fps", animation.fps}});
  return animations;
}

Json describe_scene(const Scene& scene, const std::string& file) {
  size_t triangles = 0;
  for (const Mesh& mesh : scene.meshes) triangles += mesh.triangles.size();
  size_t roots = size_t(std::count_if(scene.bones.begin(), scene.bones.end(),
                                      [](const Bone& bone) { return bone.parent < 0; }));
  Json bones = Json::array();
  for (const Bone& bone : scene.bones)
    bones.push_back({{"name", bone.name}, {"parent", bone.parent}});
  return Json{{"file", file},
              {"bone_count", scene.bones.size()},
              {"root_bones", roots},
              {"triangle_count", triangles},
              {"bones", bones},
              {"meshes", describe_geometry(scene)},
              {"textures", describe_textures(scene)},
              {"animations", describe_animations(scene)},
              {"sequences", describe_sequences(scene)},
              {"body_parts", describe_body_parts(scene)},
              {"skin_families", scene.game.texture_groups.empty()
                                    ? 1
                                    : scene.game.texture_groups.front().families.size()},
              {"controllers", scene.game.controllers.size()},
              {"attachments", scene.game.attachments.size()},
              {"hitboxes", scene.game.hitboxes.size()},
              {"warnings", scene.warnings}};
}

// Names are the file's own bytes: a newline or an escape sequence in one must not fake lines.
Json describe_file(const std::string& file, const std::string& target) {
  LoadOptions options;
  size_t smd_triangles = 0;
  const bool smd = extension_of(file) == ".smd";
  if (smd && target.empty()) options.triangle_count = &smd_triangles;
  const Scene scene = load_scene(file, options);
  Json description = describe_scene(scene, file);
  if (smd && target.empty() && !description["meshes"].empty()) {
    description["triangle_count"] = smd_triangles;
    description["meshes"][0]["triangles"] = smd_triangles; // an SMD has one mesh
  }
  Target engine;
  if (parse_target(target, &engine))
    description["preflight"] =
        describe_preflight(scene, engine_limits(engine), smd || is_modern_format(file));
  return description;
}

static void append_line(std::string& out, const std::string& line) {
  out += escape_control_characters(line) + "\n";
}

static std::string join_names(const Json& list) {
  std::string text;
  for (const auto& item : list) text += (text.empty() ? "" : ", ") + item.get<std::string>();
  return text;
}

std::string format_description(const Json& d) {
  std::string out;
  append_line(out, d["file"].get<std::string>());
  append_line(out, "  bones: " + std::to_string(d["bone_count"].get<size_t>()) + " (" +
                       std::to_string(d["root_bones"].get<size_t>()) + " root)");
  append_line(out, "  triangles: " + std::to_string(d["triangle_count"].get<size_t>()) + " in " +
                       std::to_string(d["meshes"].size()) + " mesh(es)");
  for (const auto& mesh : d["meshes"])
    append_line(out, "    " + mesh["name"].get<std::string>() + ": " +
                         std::to_string(mesh["triangles"].get<size_t>()) + " triangles");
  append_line(out, "  textures: " + std::to_string(d["textures"].size()));
  for (const auto& texture : d["textures"]) {
    std::string line = "    " + texture["name"].get<std::string>();
    if (texture.contains("width"))
      line += " " + std::to_string(texture["width"].get<int>()) + "x" +
              std::to_string(texture["height"].get<int>());
    if (!texture["flags"].empty()) line += " [" + join_names(texture["flags"]) + "]";
    append_line(out, line);
  }
  if (!d["sequences"].empty()) {
    append_line(out, "  sequences: " + std::to_string(d["sequences"].size()));
    for (const auto& s : d["sequences"]) {
      std::string line = "    " + s["name"].get<std::string>() + ": " +
                         std::to_string(s["frames"].get<int>()) + " frames at " +
                         std::to_string(s["fps"].get<float>()).substr(0, 5) + " fps";
      if (s["blends"].get<size_t>() > 1)
        line += ", " + std::to_string(s["blends"].get<size_t>()) + " blends";
      if (s["loop"].get<bool>()) line += ", loop";
      if (s.contains("activity")) line += ", " + s["activity"].get<std::string>();
      if (s["events"].get<size_t>() > 0)
        line += ", " + std::to_string(s["events"].get<size_t>()) + " events";
      append_line(out, line);
    }
  } else if (!d["animations"].empty()) {
    append_line(out, "  animations: " + std::to_string(d["animations"].size()));
    for (const auto& a : d["animations"])
      append_line(out, "    " + a["name"].get<std::string>() + ": " +
                           std::to_string(a["frames"].get<int>()) + " frames");
  }
  if (!d["body_parts"].empty()) {
    append_line(out, "  body parts: " + std::to_string(d["body_parts"].size()));
    for (const auto& part : d["body_parts"])
      append_line(out,
                  "    " + part["name"].get<std::string>() + ": " + join_names(part["models"]));
  }
  append_line(out, "  skin families: " + std::to_string(d["skin_families"].get<size_t>()) +
                       ", controllers: " + std::to_string(d["controllers"].get<size_t>()) +
                       ", attachments: " + std::to_string(d["attachments"].get<size_t>()) +
                       ", hitboxes: " + std::to_string(d["hitboxes"].get<size_t>()));
  if (d.contains("preflight")) out += format_preflight(d["preflight"]);
  if (!d["warnings"].empty()) {
    append_line(out, "  warnings: " + std::to_string(d["warnings"].size()));
    for (const auto& w : d["warnings"]) append_line(out, "    " + w.get<std::string>());
  }
  return out;
}

} // namespace gb::cli

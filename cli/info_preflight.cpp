#include "cli/info_preflight.h"

#include "core/to_goldsrc/body_parts.h"
#include "core/to_goldsrc/simplify.h"

#include <algorithm>

namespace gb::cli {

using Json = nlohmann::ordered_json;

namespace {

struct Preflight {
  const EngineLimits& limits;
  bool fitted;
  Json exceeded = Json::array();

  void check(const std::string& what, size_t count, long long limit, const std::string& fix) {
    if (count > size_t(limit))
      exceeded.push_back({{"what", what},
                          {"count", count},
                          {"limit", limit},
                          {"action", fitted && !fix.empty() ? fix : "refuse"}});
  }
};

void check_meshes(Preflight& p, const Scene& scene) {
  size_t triangles = 0;
  for (const Mesh& mesh : scene.meshes) triangles += mesh.triangles.size();
  const size_t budget = default_max_triangles(p.limits);
  if (p.fitted)
    p.check("triangles in the model", triangles, (long long)budget,
            "simplify to " + std::to_string(budget) + " (--max-triangles)");
  // A mesh of a modern file becomes one submodel or is split; a QC's body model is one.
  for (const Mesh& mesh : scene.meshes) {
    if (mesh.triangles.empty()) continue;
    const SubmodelCount count = count_submodel(scene, mesh, p.limits);
    const std::string split = "split into " + std::to_string(count.pieces) + " body parts";
    const std::string name = "mesh \"" + mesh.name + "\": ";
    p.check(name + "vertices per submodel", count.vertices, p.limits.vertices, split);
    p.check(name + "normals per submodel", count.normals, p.limits.normals, split);
    p.check(name + "triangles per submodel", count.triangles, p.limits.triangles, split);
  }
}

void check_textures(Preflight& p, const Scene& scene) {
  const int square = largest_square_texture(p.limits);
  for (const Image& image : scene.images) {
    const long long bytes = (long long)image.width * image.height + 768;
    // convert resizes every RGBA texture of a modern file to a power of two within
    // --max-texture; an 8-bit one (a BMP, a Half-Life model's texture) keeps its size.
    const bool resized = p.fitted && image.format == PixelFormat::Rgba8;
    const std::string fix =
        resized ? "resize to at most " + std::to_string(square) + " x " + std::to_string(square)
                : "";
    p.check("texture \"" + image.name + "\": bytes with the palette", size_t(bytes),
            p.limits.texture_bytes, fix);
    p.check("texture \"" + image.name + "\": texels a side",
            size_t(std::max(image.width, image.height)), p.limits.texture_side, fix);
  }
  p.check("textures", scene.materials.size(), p.limits.textures, "");
}

} // namespace

Json describe_preflight(const Scene& scene, const EngineLimits& limits, bool fitted) {
  Preflight p{limits, fitted};
  check_meshes(p, scene);
  check_textures(p, scene);
  p.check("bones", scene.bones.size(), limits.bones,
          "merge the bones whose loss deforms least into their parents (--max-bones)");
  size_t sequences = scene.game.sequences.size();
  if (fitted && sequences == 0) sequences = scene.animations.size();
  p.check("sequences", sequences, limits.sequences, "");
  p.check("body parts", scene.game.body_parts.size(), limits.body_parts, "");
  size_t models = 0;
  for (const BodyPart& part : scene.game.body_parts) models += part.models.size();
  p.check("submodels", models, limits.models, "");
  p.check("attachments", scene.game.attachments.size(), limits.attachments, "");
  p.check("bone controllers", scene.game.controllers.size(), limits.controllers, "");
  p.check("hitboxes", scene.game.hitboxes.size(), limits.hitboxes, "");
  p.check("skin families",
          scene.game.texture_groups.empty() ? 1 : scene.game.texture_groups[0].families.size(),
          limits.skin_families, "");
  return Json{{"target", limits.name}, {"engine", limits.engine}, {"exceeded", p.exceeded}};
}

std::string format_preflight(const Json& preflight) {
  std::string out = "  pre-flight for " + preflight["target"].get<std::string>() + " (" +
                    preflight["engine"].get<std::string>() + "): ";
  if (preflight["exceeded"].empty()) return out + "within every limit\n";
  out += std::to_string(preflight["exceeded"].size()) + " limit(s) exceeded\n";
  for (const auto& e : preflight["exceeded"])
    out += "    " + e["what"].get<std::string>() + ": " + std::to_string(e["count"].get<size_t>()) +
           ", limit " + std::to_string(e["limit"].get<long long>()) + ": " +
           e["action"].get<std::string>() + "\n";
  return out;
}

} // namespace gb::cli

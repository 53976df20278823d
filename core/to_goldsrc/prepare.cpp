#include "core/to_goldsrc/prepare.h"

#include "core/error.h"
#include "core/textures/resize.h"
#include "core/textures/vertex_colors.h"
#include "core/to_goldsrc/bone_limit.h"
#include "core/to_goldsrc/missing_uvs.h"
#include "core/to_goldsrc/sequences_from_animations.h"
#include "core/to_goldsrc/simplify.h"
#include "core/to_goldsrc/texture_names.h"

#include <cstdio>

namespace gb {
namespace {

bool has_split_weights(const Scene& scene) {
  for (const Mesh& mesh : scene.meshes)
    for (const Triangle& t : mesh.triangles)
      for (const Vertex& v : t.corners)
        if (v.weights.size() > 1) return true;
  return false;
}

const char* method_name(RebindMethod method) {
  switch (method) {
  case RebindMethod::MaxWeight:
    return "max-weight";
  case RebindMethod::MinError:
    return "min-error";
  case RebindMethod::Helpers:
    return "helpers";
  }
  return "?";
}

std::string rebind_line(const RebindReport& r, RebindMethod method) {
  char text[256];
  std::snprintf(text, sizeof text,
                "rigid rebinding (%s): error against the source skinning mean %.3f max %.3f "
                "units (heaviest weight: mean %.3f max %.3f), %d helper bones for %d vertices",
                method_name(method), r.result.mean, r.result.max, r.max_weight.mean,
                r.max_weight.max, r.helper_bones, r.helper_vertices);
  return text;
}

int bone_budget(const GoldsrcOptions& options) {
  return options.max_bones > 0 ? options.max_bones : options.limits.bones;
}

std::string xash_hint(const EngineLimits& limits) {
  return limits.texture_bytes < kXashLimits.texture_bytes ? " (or --target xash)" : "";
}

// An 8-bit texture (a BMP, a Half-Life model's texture) keeps its size, so one the target cannot
// hold is refused now rather than by the compiler once everything else is done.
void check_kept_textures(const Scene& scene, const GoldsrcOptions& options) {
  const EngineLimits& limits = options.limits;
  for (const Material& material : scene.materials) {
    if (material.image < 0 || size_t(material.image) >= scene.images.size()) continue;
    const Image& image = scene.images[size_t(material.image)];
    if (image.format != PixelFormat::Indexed8) continue;
    const long long bytes = (long long)image.width * image.height + 768;
    if (bytes > limits.texture_bytes || image.width > limits.texture_side ||
        image.height > limits.texture_side)
      fail_in_file(options.source,
                   "texture '" + image.name + "' is " + std::to_string(image.width) + "x" +
                       std::to_string(image.height) + " 8-bit, kept at its size, and " +
                       limits.engine + " holds at most " + std::to_string(limits.texture_bytes) +
                       " bytes with the palette; scale it down" + xash_hint(limits));
  }
}

} // namespace

void check_goldsrc_options(const GoldsrcOptions& options) {
  const EngineLimits& limits = options.limits;
  const int square = largest_square_texture(limits);
  if (power_of_two_size(1 << 30, options.textures.max_size) > square)
    fail_in_file(options.source, "--max-texture " + std::to_string(options.textures.max_size) +
                                     ": " + limits.engine + " textures hold at most " +
                                     std::to_string(limits.texture_bytes) +
                                     " bytes with their palette, a square texture at most " +
                                     std::to_string(square) + " x " + std::to_string(square) +
                                     "; use " + std::to_string(square) + " or less" +
                                     xash_hint(limits));
  if (bone_budget(options) > limits.bones)
    fail_in_file(options.source, "--max-bones " + std::to_string(options.max_bones) + ": " +
                                     limits.engine + " models hold at most " +
                                     std::to_string(limits.bones) + " bones");
}

GoldsrcReport prepare_for_goldsrc(Scene& scene, const GoldsrcOptions& options) {
  check_goldsrc_options(options); // before any work: what the target refuses is refused now
  check_kept_textures(scene, options);
  GoldsrcReport report;
  const int max_bones = bone_budget(options);
  pose_every_bone(scene);
  drop_unused_bones(scene, &report.lines);
  merge_bones_to_limit(scene, max_bones, options.source, &report.lines);
  // Before rebinding: it then works on the kept vertices, each with its source weights.
  simplify_to_budget(
      scene, options.max_triangles ? options.max_triangles : default_max_triangles(options.limits),
      &report.lines);
  report.skinned = has_split_weights(scene);
  if (report.skinned) {
    RebindOptions rebind = options.rebind;
    rebind.max_bones = max_bones;
    report.rebind = rebind_rigidly(scene, rebind);
    report.lines.push_back(rebind_line(report.rebind, rebind.method));
  }
  make_missing_uvs(scene, &report.lines);   // before the bake: a texture multiplied needs uvs
  bake_vertex_colors(scene, &report.lines); // GoldSrc has no vertex colours
  name_textures_for_goldsrc(scene);
  make_textures_indexed(scene, options.textures, &report.lines);
  build_body_parts(scene, options.limits, options.source, &report.lines);
  add_sequences_for_animations(scene, &report.lines, options.motion);
  return report;
}

} // namespace gb

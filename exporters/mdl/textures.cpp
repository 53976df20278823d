// Textures, skin families and texel coordinates (studiomdl-behaviour.md §11).
//
// Decisions where Valve's behaviour is a bug or the docs leave room:
//  - No cropping, no packing, no width padding (the studiomdl++ choice, §11.5 / §18): a texture
//    is stored at its source size and s = round(u*W), t = round((1-v)*H). The engine samples at
//    s/W, t/H, so decoding gives back u exactly up to half a texel. Padding the width to a
//    multiple of 4 would either change that ratio or need resampling; engines accept any width.
//  - UVs outside [0,1] are kept (the engine wraps); only a triangle whose texels would leave
//    the i16 range is moved by whole texture repeats.
//  - CHROME textures (name contains "chrome"): stored as Valve stores them, the 64x64 window
//    (columns 0..63 of the bottom 64 rows, wrapping), because the engine generates chrome
//    coordinates in a 0..64 texel range; a different source size is reported in `messages`.
//    Their stored coordinates are s = 0, t = 63 like Valve's (the engine ignores them).
//  - Size limit: Valve's width*height + 768 <= kMaxTextureBytes (640*480). studiomdl++ raises
//    it to 1 MiB, but only Valve's limit is known to load in every engine, so it is an error.
//  - Textures are the materials a body uses, $texturegroup names, or that carry an image (a
//    texture the QC or the decompiled model names without a mesh using it, as Valve stores
//    every texture it was given), in material order (the QC's order of first reference).
#include "core/error.h"
#include "core/files.h"
#include "core/strings.h"
#include "exporters/mdl/geometry_steps.h"
#include "formats/mdl/mdl_layout.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

namespace gb::compile {
namespace {

constexpr int kChromeSize = 64;

const std::string& source_of(const CompileOptions& options) {
  return options.source_name;
}

std::vector<uint8_t> materials_in_use(const Scene& scene) {
  std::vector<uint8_t> used(scene.materials.size(), 0);
  auto mark = [&](int m) {
    if (m >= 0 && size_t(m) < used.size()) used[size_t(m)] = 1;
  };
  for (const BodyPart& part : scene.game.body_parts)
    for (const BodyModel& bm : part.models) {
      if (bm.mesh < 0 || size_t(bm.mesh) >= scene.meshes.size()) continue;
      for (const Triangle& tri : scene.meshes[size_t(bm.mesh)].triangles) mark(tri.material);
    }
  if (!scene.game.texture_groups.empty())
    for (const auto& family : scene.game.texture_groups[0].families)
      for (int m : family) mark(m);
  for (size_t m = 0; m < scene.materials.size(); ++m)
    if (scene.materials[m].image >= 0) mark(int(m));
  return used;
}

// The image a texture takes: its own, or the one named by a -t replacement.
struct Source {
  std::string name;
  const Image* image = nullptr;
};

bool names_image(const Image& image, const std::string& wanted) {
  if (equals_ignore_case(image.name, wanted)) return true;
  const std::string base =
      std::filesystem::path(normalize_separators(image.name)).filename().string();
  return equals_ignore_case(base, wanted);
}

Source texture_source(const Scene& scene, const Material& material, const CompileOptions& options) {
  Source src{material.name, nullptr};
  if (material.image >= 0 && size_t(material.image) < scene.images.size())
    src.image = &scene.images[size_t(material.image)];
  for (const auto& [replacement, original] : options.texture_replacements) {
    if (!original.empty() && !equals_ignore_case(original, material.name)) continue;
    src.name = replacement;
    src.image = nullptr;
    for (const Image& image : scene.images)
      if (names_image(image, replacement)) src.image = &image;
    if (!src.image)
      fail_in_file(source_of(options), "-t replacement texture '" + replacement + "' for '" +
                                           material.name +
                                           "' has no loaded image; load that BMP into the scene");
    break;
  }
  return src;
}

uint8_t gamma_corrected(uint8_t p, float gamma) {
  const double v = 255.0 * std::pow(double(p) / 255.0, double(gamma) / 1.8);
  return uint8_t(std::clamp(v, 0.0, 255.0)); // truncation, as Valve's compiler does
}

// Valve's chrome window: columns 0..63, the bottom 64 rows, the source tiling.
std::vector<uint8_t> chrome_window(const Image& image) {
  std::vector<uint8_t> out(size_t(kChromeSize) * kChromeSize);
  for (int r = 0; r < kChromeSize; ++r) {
    const int src_row =
        ((image.height - kChromeSize + r) % image.height + image.height) % image.height;
    for (int c = 0; c < kChromeSize; ++c)
      out[size_t(r) * kChromeSize + size_t(c)] =
          image.pixels[size_t(src_row) * size_t(image.width) + size_t(c % image.width)];
  }
  return out;
}

void check_image(const Source& src, const Material& material, const CompileOptions& options) {
  const std::string& file = source_of(options);
  if (!src.image)
    fail_in_file(file, "texture '" + src.name + "' (material '" + material.name +
                           "') has no image: load the textures (BMP) before compiling");
  const Image& img = *src.image;
  if (img.format != PixelFormat::Indexed8)
    fail_in_file(file, "texture '" + src.name +
                           "' is not 8-bit indexed; convert it to a 256-colour BMP first");
  if (img.width <= 0 || img.height <= 0 ||
      img.pixels.size() != size_t(img.width) * size_t(img.height))
    fail_in_file(file, "texture '" + src.name + "' has inconsistent size " +
                           std::to_string(img.width) + "x" + std::to_string(img.height));
  const long long bytes = (long long)img.width * img.height + 768;
  const EngineLimits& limits = options.limits;
  if (bytes > limits.texture_bytes)
    fail_in_file(file, "texture '" + src.name + "' is " + std::to_string(img.width) + "x" +
                           std::to_string(img.height) + " = " + std::to_string(bytes) +
                           " bytes with its palette, above the limit of " +
                           std::to_string(limits.texture_bytes) +
                           (limits.texture_bytes == 640 * 480 ? " (640*480)" : "") +
                           "; scale the image down");
  if (img.width > limits.texture_side || img.height > limits.texture_side)
    fail_in_file(file, "texture '" + src.name + "' is " + std::to_string(img.width) + "x" +
                           std::to_string(img.height) + ", " + limits.engine + " loads at most " +
                           std::to_string(limits.texture_side) +
                           " texels a side; scale the image down");
}

compiled::Texture make_texture(const Scene& scene, const Material& material,
                               const CompileOptions& options, std::vector<std::string>* messages) {
  const Source src = texture_source(scene, material, options);
  check_image(src, material, options);
  const Image& img = *src.image;
  compiled::Texture tex;
  tex.name = src.name;
  tex.flags = int32_t(material.flags &
                      (kFlatshade | kChrome | kFullbright | kNoMips | kAdditive | kMasked));
  if (contains_ignore_case(src.name, "chrome")) tex.flags |= kChrome | kFlatshade;
  tex.palette = img.palette;
  if (scene.game.gamma != 1.8f)
    for (uint8_t& p : tex.palette) p = gamma_corrected(p, scene.game.gamma);
  if (tex.flags & kChrome) {
    if ((img.width != kChromeSize || img.height != kChromeSize) && messages)
      messages->push_back(source_of(options) + ": chrome texture '" + src.name + "' is " +
                          std::to_string(img.width) + "x" + std::to_string(img.height) +
                          "; stored as its 64x64 window (bottom-left), author chrome 64x64");
    tex.width = tex.height = kChromeSize;
    tex.pixels = chrome_window(img);
  } else {
    tex.width = img.width;
    tex.height = img.height;
    tex.pixels = img.pixels;
  }
  return tex;
}

// §11.7: row f starts as the identity; slot k's column (the row-0 texture) gets row f's texture.
void build_skin_families(const Scene& scene, const TextureTable& table, compiled::Model& model,
                         const CompileOptions& options, std::vector<std::string>* messages) {
  const int count = int(model.textures.size());
  const auto& groups = scene.game.texture_groups;
  auto texture_of = [&](int material) {
    if (material < 0 || size_t(material) >= table.material_to_texture.size() ||
        table.material_to_texture[size_t(material)] < 0)
      fail_in_file(source_of(options), "$texturegroup names an unknown texture");
    return table.material_to_texture[size_t(material)];
  };
  if (groups.empty() || groups[0].families.empty()) {
    model.skin_ref_count = count;
    model.skin_families.assign(1, std::vector<int16_t>(size_t(count)));
    for (int c = 0; c < count; ++c) model.skin_families[0][size_t(c)] = int16_t(c);
    return;
  }
  const TextureGroup& group = groups[0];
  if (group.families.size() > size_t(options.limits.skin_families))
    fail_in_file(source_of(options), "$texturegroup " + group.name + " has " +
                                         std::to_string(group.families.size()) +
                                         " skin families, the limit is " +
                                         std::to_string(options.limits.skin_families));
  // Columns: every texture a mesh can reference (all of them but replacement-only ones at the
  // end), at least up to the slots of the first family.
  int refs = 0;
  for (const BodyPart& part : scene.game.body_parts)
    for (const BodyModel& bm : part.models)
      if (bm.mesh >= 0 && size_t(bm.mesh) < scene.meshes.size())
        for (const Triangle& tri : scene.meshes[size_t(bm.mesh)].triangles)
          refs = std::max(refs, texture_of(tri.material) + 1);
  for (int m : group.families[0]) refs = std::max(refs, texture_of(m) + 1);
  model.skin_ref_count = refs;
  model.skin_families.clear();
  for (const auto& family : group.families) {
    if (family.size() != group.families[0].size())
      fail_in_file(source_of(options),
                   "$texturegroup " + group.name + ": every skin family must list " +
                       std::to_string(group.families[0].size()) + " textures, like the first");
    std::vector<int16_t> row(static_cast<size_t>(refs));
    for (int c = 0; c < refs; ++c) row[size_t(c)] = int16_t(c);
    for (size_t k = 0; k < family.size(); ++k) {
      const int slot = texture_of(group.families[0][k]), tex = texture_of(family[k]);
      row[size_t(slot)] = int16_t(tex);
      // Texel coordinates are absolute: a replacement of another size shows misaligned.
      const compiled::Texture &a = model.textures[size_t(slot)], &b = model.textures[size_t(tex)];
      if (messages && (a.width != b.width || a.height != b.height))
        messages->push_back(source_of(options) + ": skin family texture '" + b.name + "' is " +
                            std::to_string(b.width) + "x" + std::to_string(b.height) +
                            " but replaces '" + a.name + "' of " + std::to_string(a.width) + "x" +
                            std::to_string(a.height) + "; make them the same size");
    }
    model.skin_families.push_back(std::move(row));
  }
}

} // namespace

TextureTable compile_textures(const Scene& scene, const CompileOptions& options,
                              compiled::Model& model, std::vector<std::string>* messages) {
  const std::vector<uint8_t> used = materials_in_use(scene);
  const auto count = std::count(used.begin(), used.end(), uint8_t(1));
  if (count > options.limits.textures)
    fail_in_file(source_of(options),
                 "the model uses " + std::to_string(count) + " textures, the limit is " +
                     std::to_string(options.limits.textures) + "; merge textures into atlases");
  TextureTable table;
  table.material_to_texture.assign(scene.materials.size(), -1);
  model.textures.clear();
  for (size_t m = 0; m < scene.materials.size(); ++m) {
    if (!used[m]) continue;
    table.material_to_texture[m] = int(model.textures.size());
    model.textures.push_back(make_texture(scene, scene.materials[m], options, messages));
  }
  build_skin_families(scene, table, model, options, messages);
  return table;
}

std::array<std::array<int16_t, 2>, 3> texel_coordinates(const Triangle& triangle,
                                                        const compiled::Texture& texture,
                                                        const std::string& where) {
  std::array<std::array<int16_t, 2>, 3> out{};
  if (texture.flags & kChrome) {
    for (auto& st : out) st = {0, int16_t(kChromeSize - 1)};
    return out;
  }
  std::array<std::array<double, 2>, 3> texels{};
  double min_s = 0, min_t = 0, max_s = 0, max_t = 0;
  for (int i = 0; i < 3; ++i) {
    const glm::vec2 uv = triangle.corners[size_t(i)].uv;
    texels[size_t(i)] = {std::round(double(uv.x) * texture.width),
                         std::round((1.0 - double(uv.y)) * texture.height)};
    min_s = i ? std::min(min_s, texels[size_t(i)][0]) : texels[size_t(i)][0];
    max_s = i ? std::max(max_s, texels[size_t(i)][0]) : texels[size_t(i)][0];
    min_t = i ? std::min(min_t, texels[size_t(i)][1]) : texels[size_t(i)][1];
    max_t = i ? std::max(max_t, texels[size_t(i)][1]) : texels[size_t(i)][1];
  }
  // Whole repeats bring a far-away triangle back next to the texture (the engine wraps).
  const double lo = -32768.0, hi = 32767.0;
  const double shift_s =
      (min_s < lo || max_s > hi) ? std::floor(min_s / texture.width) * texture.width : 0.0;
  const double shift_t =
      (min_t < lo || max_t > hi) ? std::floor(min_t / texture.height) * texture.height : 0.0;
  for (int i = 0; i < 3; ++i) {
    const double s = texels[size_t(i)][0] - shift_s, t = texels[size_t(i)][1] - shift_t;
    if (s < lo || s > hi || t < lo || t > hi)
      fail_in_file(where, "a triangle on texture '" + texture.name +
                              "' spans more texels than 16 bits hold; split it");
    out[size_t(i)] = {int16_t(s), int16_t(t)};
  }
  return out;
}

} // namespace gb::compile

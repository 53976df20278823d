// Assimp materials as scene materials: unique names, the diffuse (or base colour) texture
// from a file beside the model or embedded in it, flags from opacity and shading.
#include "importers/assimp/assimp_internal.h"

#include "core/error.h"
#include "core/files.h"
#include "core/outside_files.h"
#include "core/strings.h"
#include "importers/image/image_reader.h"
#include "importers/image/picture_header.h"

#include <optional>

#include <assimp/GltfMaterial.h>
#include <assimp/material.h>

namespace gb::assimp_in {
namespace {

namespace fs = std::filesystem;

// Textures already decoded, by file or embedded index, so that shared images load once.
using ImageCache = std::map<std::string, int>;

std::vector<bool> used_materials(const aiScene& scene) {
  std::vector<bool> used(scene.mNumMaterials, false);
  for (unsigned m = 0; m < scene.mNumMeshes; ++m) {
    const aiMesh& mesh = *scene.mMeshes[m];
    if ((mesh.mPrimitiveTypes & aiPrimitiveType_TRIANGLE) && mesh.mMaterialIndex < used.size())
      used[mesh.mMaterialIndex] = true;
  }
  return used;
}

// Printable, non-empty and unique ignoring case (scene materials are matched that way).
std::string unique_name(std::string name, unsigned index, std::set<std::string>& taken) {
  std::erase_if(name, [](char c) { return uint8_t(c) < 0x20 || c == 0x7F; });
  if (name.empty()) name = "material" + std::to_string(index);
  std::string candidate = name;
  for (int n = 2; !taken.insert(to_lower_ascii(candidate)).second; ++n)
    candidate = name + "_" + std::to_string(n);
  return candidate;
}

std::string embedded_name(const aiTexture& texture, int index) {
  std::string name = fs::path(normalize_separators(texture.mFilename.C_Str())).filename().string();
  if (name.empty()) name = "embedded" + std::to_string(index);
  if (fs::path(name).extension().empty() && texture.achFormatHint[0])
    name += std::string(".") + texture.achFormatHint;
  return name;
}

// Raw aiTexel data (b, g, r, a per texel, first row at the top).
Image raw_image(const aiTexture& texture, const std::string& name) {
  if (texture.mWidth > 16384 || texture.mHeight > 16384)
    fail_in_file(name, "embedded texture is " + std::to_string(texture.mWidth) + "x" +
                           std::to_string(texture.mHeight));
  Image image;
  image.name = name;
  image.format = PixelFormat::Rgba8;
  image.width = int(texture.mWidth);
  image.height = int(texture.mHeight);
  const size_t texels = size_t(texture.mWidth) * texture.mHeight;
  for (size_t i = 0; i < texels; ++i) {
    const aiTexel& t = texture.pcData[i];
    image.pixels.insert(image.pixels.end(), {t.r, t.g, t.b, t.a});
  }
  return image;
}

Image embedded_image(const aiTexture& texture, int index) {
  const std::string name = embedded_name(texture, index);
  if (texture.mHeight > 0) return raw_image(texture, name);
  const auto* bytes = reinterpret_cast<const uint8_t*>(texture.pcData);
  return decode_image(std::span<const uint8_t>(bytes, texture.mWidth), name);
}

// The texture file: the path as written below the model's folder, else its bare file name
// there (exporters often write absolute paths of the artist's machine).
// A file outside the model's folder tree is refused (core/outside_files.h): *outside says so.
std::optional<fs::path> texture_file(const Context& ctx, const std::string& path, bool* outside) {
  if (!ctx.external_files) return std::nullopt;
  std::error_code ec;
  for (const std::string& candidate :
       {normalize_separators(path), fs::path(normalize_separators(path)).filename().string()}) {
    const std::optional<fs::path> found = find_file_ignore_case(ctx.folder, candidate);
    if (!found || !fs::is_regular_file(*found, ec)) continue;
    if (ctx.allow_outside || lies_inside(*found, ctx.folder)) return found;
    *outside = true;
  }
  return std::nullopt;
}

// Adds the pixels `path`'s image says it has (from the header, before decoding) to the
// model's total, refusing the file when the total passes the budget. Pictures without a
// header we read (TGA, BMP...) are counted once decoded.
void count_pixels(Context& ctx, const std::string& path, uint64_t width, uint64_t height) {
  ctx.texture_pixels += width * height;
  if (ctx.max_pixels > 0 && ctx.texture_pixels > ctx.max_pixels)
    ctx.fail("texture '" + path + "': " + std::to_string(width) + " x " + std::to_string(height) +
             " pixels; the textures the model uses would hold " +
             std::to_string(ctx.texture_pixels) + " pixels, more than the budget of " +
             std::to_string(ctx.max_pixels >> 20) + " megapixels (--max-pixels)");
}

std::optional<PictureHeader> header_of(const aiTexture* embedded,
                                       const std::optional<fs::path>& file) {
  if (embedded && embedded->mHeight == 0)
    return read_picture_header(
        {reinterpret_cast<const uint8_t*>(embedded->pcData), embedded->mWidth});
  if (embedded) return PictureHeader{"raw", embedded->mWidth, embedded->mHeight, 0};
  try {
    const std::string bytes = read_file(*file);
    return read_picture_header({reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size()});
  } catch (const Error&) {
    return std::nullopt; // read_image names the problem
  }
}

int load_image(Context& ctx, const aiScene& scene, const std::string& path, ImageCache& cache,
               Scene& out) {
  const auto [embedded, index] = scene.GetEmbeddedTextureAndIndex(path.c_str());
  bool outside = false;
  const std::optional<fs::path> file = embedded ? std::nullopt : texture_file(ctx, path, &outside);
  const std::string key = embedded ? "*" + std::to_string(index) : file ? file->string() : "";
  if (key.empty()) {
    ctx.warn_once("texture " + path, (outside ? "texture " + outside_reference_text(path)
                                              : "texture '" + path + "' not found") +
                                         "; the material keeps its diffuse colour");
    return -1;
  }
  if (const auto found = cache.find(key); found != cache.end()) return found->second;
  const std::optional<PictureHeader> header = header_of(embedded, file);
  if (header) count_pixels(ctx, path, header->width, header->height);
  int image = -1;
  try {
    out.images.push_back(embedded ? embedded_image(*embedded, index) : read_image(*file));
    image = int(out.images.size()) - 1;
  } catch (const Error& e) {
    ctx.warn("texture '" + path + "' unreadable (" + e.what() +
             "); the material keeps its "
             "diffuse colour");
  }
  if (!header && image >= 0)
    count_pixels(ctx, path, uint64_t(out.images.back().width), uint64_t(out.images.back().height));
  cache.emplace(key, image);
  return image;
}

std::optional<std::string> texture_path(const aiMaterial& m, aiTextureType& type) {
  for (aiTextureType t : {aiTextureType_DIFFUSE, aiTextureType_BASE_COLOR}) {
    aiString path;
    if (m.GetTextureCount(t) > 0 && m.GetTexture(t, 0, &path) == AI_SUCCESS && path.length > 0) {
      type = t;
      return std::string(path.C_Str());
    }
  }
  return std::nullopt;
}

glm::vec4 base_color(const aiMaterial& m) {
  aiColor4D colour(1.0f, 1.0f, 1.0f, 1.0f);
  if (m.Get(AI_MATKEY_BASE_COLOR, colour) != AI_SUCCESS) {
    aiColor3D diffuse(1.0f, 1.0f, 1.0f);
    if (m.Get(AI_MATKEY_COLOR_DIFFUSE, diffuse) == AI_SUCCESS)
      colour = aiColor4D(diffuse.r, diffuse.g, diffuse.b, 1.0f);
  }
  float opacity = 1.0f;
  if (m.Get(AI_MATKEY_OPACITY, opacity) == AI_SUCCESS) colour.a *= opacity;
  return {colour.r, colour.g, colour.b, colour.a};
}

// As read_gltf: alpha testing -> masked, unlit -> fullbright, blending warned and left opaque
// (Half-Life's additive looks nothing like alpha blending).
uint32_t material_flags(Context& ctx, const aiMaterial& m, const std::string& name) {
  uint32_t flags = 0;
  aiString alpha_mode;
  const bool has_mode = m.Get(AI_MATKEY_GLTF_ALPHAMODE, alpha_mode) == AI_SUCCESS;
  if (has_mode && std::string(alpha_mode.C_Str()) == "MASK") flags |= kMasked;
  float opacity = 1.0f;
  const bool translucent = m.Get(AI_MATKEY_OPACITY, opacity) == AI_SUCCESS && opacity < 0.999f;
  if ((has_mode && std::string(alpha_mode.C_Str()) == "BLEND") ||
      (!has_mode && (translucent || m.GetTextureCount(aiTextureType_OPACITY) > 0)))
    ctx.warn("material '" + name +
             "': transparency has no Half-Life equivalent; left opaque "
             "(set additive or masked in the QC if wanted)");
  int shading = 0;
  if (m.Get(AI_MATKEY_SHADING_MODEL, shading) == AI_SUCCESS && shading == aiShadingMode_Unlit)
    flags |= kFullbright;
  return flags;
}

} // namespace

MaterialTable read_materials(Context& ctx, const aiScene& scene, Scene& out) {
  const std::vector<bool> used = used_materials(scene);
  MaterialTable table;
  table.scene_material.assign(scene.mNumMaterials, -1);
  table.uv_channel.assign(scene.mNumMaterials, 0);
  std::set<std::string> taken;
  ImageCache cache;
  for (unsigned i = 0; i < scene.mNumMaterials; ++i) {
    if (!used[i]) continue;
    const aiMaterial& m = *scene.mMaterials[i];
    Material material;
    material.name = unique_name(m.GetName().C_Str(), i, taken);
    material.flags = material_flags(ctx, m, material.name);
    material.base_color = base_color(m);
    aiTextureType type = aiTextureType_DIFFUSE;
    if (const std::optional<std::string> path = texture_path(m, type)) {
      material.image = load_image(ctx, scene, *path, cache, out);
      int channel = 0;
      if (m.Get(AI_MATKEY_UVWSRC(type, 0), channel) == AI_SUCCESS && channel >= 0)
        table.uv_channel[i] = unsigned(channel);
    }
    table.scene_material[i] = int(out.materials.size());
    out.materials.push_back(std::move(material));
  }
  return table;
}

} // namespace gb::assimp_in

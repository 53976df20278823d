// glTF materials as scene materials, base colour images decoded to RGBA8, and the texture
// coordinate set and KHR_texture_transform each material's texture uses.
#include "importers/gltf/gltf_internal.h"

#include <cmath>
#include <filesystem>

#include <nlohmann/json.hpp>

namespace gb::gltf_in {
namespace {

using Json = nlohmann::json;

std::string image_name(const tinygltf::Image& image, size_t index) {
  if (!image.uri.empty() && image.uri.rfind("data:", 0) != 0)
    return std::filesystem::path(image.uri).filename().string();
  const std::string ext = image.mimeType == "image/jpeg" ? ".jpg" : ".png";
  return (image.name.empty() ? "image" + std::to_string(index) : image.name) + ext;
}

Image convert_image(Context& ctx, const tinygltf::Image& source, size_t index) {
  Image image;
  image.name = image_name(source, index);
  image.format = PixelFormat::Rgba8;
  const size_t pixels = size_t(std::max(0, source.width)) * size_t(std::max(0, source.height));
  const int bytes = source.bits == 16 ? 2 : 1;
  if (source.component != 4 || pixels == 0 || source.image.size() < pixels * 4 * size_t(bytes)) {
    ctx.warn("image " + std::to_string(index) + " (" + image.name +
             "): no pixels decoded; materials using it get a "
             "plain texture of their base colour");
    return image;
  }
  image.width = source.width;
  image.height = source.height;
  image.pixels.resize(pixels * 4);
  // 16-bit PNGs: keep the high byte (little-endian storage from stb).
  for (size_t i = 0; i < pixels * 4; ++i)
    image.pixels[i] = bytes == 2 ? source.image[i * 2 + 1] : source.image[i];
  restore_exact_texture(ctx, source, index, image);
  return image;
}

// KHR_texture_transform as a matrix on glTF uvs: T * R * S (extension specification).
TextureUse texture_use(const tinygltf::TextureInfo& info) {
  TextureUse use;
  use.texcoord = info.texCoord;
  auto found = info.extensions.find("KHR_texture_transform");
  if (found == info.extensions.end()) return use;
  const tinygltf::Value& t = found->second;
  auto number = [&](const char* key, int i, double fallback) {
    if (!t.Has(key)) return fallback;
    const tinygltf::Value& v = t.Get(key);
    if (i < 0) return v.IsNumber() ? v.GetNumberAsDouble() : fallback;
    return v.IsArray() && v.ArrayLen() > size_t(i) && v.Get(i).IsNumber()
               ? v.Get(i).GetNumberAsDouble()
               : fallback;
  };
  const float r = float(number("rotation", -1, 0.0));
  glm::mat3 scale(1.0f), rotation(1.0f), translation(1.0f);
  scale[0][0] = float(number("scale", 0, 1.0));
  scale[1][1] = float(number("scale", 1, 1.0));
  rotation[0] = {std::cos(r), -std::sin(r), 0.0f};
  rotation[1] = {std::sin(r), std::cos(r), 0.0f};
  translation[2] = {float(number("offset", 0, 0.0)), float(number("offset", 1, 0.0)), 1.0f};
  use.transform = translation * rotation * scale;
  if (t.Has("texCoord") && t.Get("texCoord").IsInt()) use.texcoord = t.Get("texCoord").Get<int>();
  return use;
}

int image_of_texture(Context& ctx, int texture, const std::vector<int>& scene_image) {
  const auto& textures = ctx.model.textures;
  if (texture < 0) return -1;
  if (size_t(texture) >= textures.size())
    ctx.fail("texture " + std::to_string(texture) + " does not exist");
  const int source = textures[size_t(texture)].source;
  if (source < 0) return -1; // only an extension source (BasisU, WebP): nothing decoded
  if (size_t(source) >= scene_image.size())
    ctx.fail("texture " + std::to_string(texture) + ": image " + std::to_string(source) +
             " does not exist");
  return scene_image[size_t(source)];
}

// Flags: goldbridge's own extras say exactly what they were; otherwise from the glTF look.
uint32_t material_flags(Context& ctx, const tinygltf::Material& m, size_t index) {
  if (!m.extras_json_string.empty()) {
    const Json extras = Json::parse(m.extras_json_string, nullptr, false);
    if (extras.is_object() && extras.contains("flags") && extras["flags"].is_number_unsigned())
      return extras["flags"].get<uint32_t>();
  }
  uint32_t flags = 0;
  if (m.alphaMode == "MASK") flags |= kMasked;
  if (m.alphaMode == "BLEND")
    ctx.warn("material " + std::to_string(index) + " (" + m.name +
             "): alphaMode BLEND has no Half-Life equivalent; left opaque (set additive or "
             "masked in the QC if wanted)");
  if (m.extensions.count("KHR_materials_unlit")) flags |= kFullbright;
  return flags;
}

std::string material_name(const tinygltf::Material& m, size_t index) {
  if (!m.extras_json_string.empty()) {
    const Json extras = Json::parse(m.extras_json_string, nullptr, false);
    if (extras.is_object() && extras.contains("texture") && extras["texture"].is_string())
      return extras["texture"].get<std::string>();
  }
  return m.name.empty() ? "material" + std::to_string(index) : m.name;
}

} // namespace

MaterialTable read_materials(Context& ctx, Scene& scene) {
  std::vector<int> scene_image;
  for (size_t i = 0; i < ctx.model.images.size(); ++i) {
    if (i >= ctx.image_wanted.size() || !ctx.image_wanted[i]) { // never decoded: nothing uses it
      scene_image.push_back(-1);
      continue;
    }
    Image image = convert_image(ctx, ctx.model.images[i], i);
    scene_image.push_back(image.pixels.empty() ? -1 : int(scene.images.size()));
    if (!image.pixels.empty()) scene.images.push_back(std::move(image));
  }
  MaterialTable table;
  for (size_t i = 0; i < ctx.model.materials.size(); ++i) {
    const tinygltf::Material& m = ctx.model.materials[i];
    const auto& pbr = m.pbrMetallicRoughness;
    Material material;
    material.name = material_name(m, i);
    material.flags = material_flags(ctx, m, i);
    material.image = image_of_texture(ctx, pbr.baseColorTexture.index, scene_image);
    for (size_t c = 0; c < 4 && c < pbr.baseColorFactor.size(); ++c)
      material.base_color[int(c)] = float(pbr.baseColorFactor[c]);
    table.uses.push_back(texture_use(pbr.baseColorTexture));
    scene.materials.push_back(std::move(material));
  }
  return table;
}

int default_material(Scene& scene, MaterialTable& table) {
  if (table.default_material < 0) {
    table.default_material = int(scene.materials.size());
    Material material;
    material.name = "default";
    scene.materials.push_back(material);
  }
  return table.default_material;
}

} // namespace gb::gltf_in

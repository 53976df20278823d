// Decoding the images a glTF's materials use, after the whole document is parsed: tinygltf
// would decode every image as it parses (a 16000 x 16000 PNG of 775 KB took 87 s and 5 GiB,
// five more unused ones 12 GiB), so the load callback only keeps the encoded bytes and this
// step decodes what the model shows, within a pixel budget checked before anything is decoded.
#include "importers/gltf/gltf_internal.h"
#include "importers/image/picture_header.h"

#include <optional>
#include <span>
#include <string_view>

namespace gb::gltf_in {
namespace {

std::string trimmed(std::string text) {
  while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
  return text;
}

// The image of a texture index, or -1 (no texture, or indices tinygltf or read_materials
// report themselves).
int source_of(const tinygltf::Model& model, int texture) {
  if (texture < 0 || size_t(texture) >= model.textures.size()) return -1;
  const int source = model.textures[size_t(texture)].source;
  return source >= 0 && size_t(source) < model.images.size() ? source : -1;
}

// The materials a primitive is drawn with: its own, and those KHR_materials_variants maps it
// to (the skin families of a model goldbridge wrote, a viewer's variants).
std::vector<int> materials_of(const tinygltf::Primitive& primitive) {
  std::vector<int> materials{primitive.material};
  const auto variants = primitive.extensions.find("KHR_materials_variants");
  if (variants == primitive.extensions.end()) return materials;
  const tinygltf::Value& mappings = variants->second.Get("mappings");
  if (!mappings.IsArray()) return materials;
  for (size_t i = 0; i < mappings.ArrayLen(); ++i) {
    const tinygltf::Value& material = mappings.Get(int(i)).Get("material");
    if (material.IsInt()) materials.push_back(material.GetNumberAsInt());
  }
  return materials;
}

// Per image: is it the base colour of a material some mesh node draws with, or maps to?
std::vector<uint8_t> wanted_images(const tinygltf::Model& model) {
  std::vector<uint8_t> wanted(model.images.size(), 0);
  for (const tinygltf::Node& node : model.nodes) {
    if (node.mesh < 0 || size_t(node.mesh) >= model.meshes.size()) continue;
    for (const tinygltf::Primitive& primitive : model.meshes[size_t(node.mesh)].primitives)
      for (const int index : materials_of(primitive)) {
        if (index < 0 || size_t(index) >= model.materials.size()) continue;
        const tinygltf::Material& material = model.materials[size_t(index)];
        const int image = source_of(model, material.pbrMetallicRoughness.baseColorTexture.index);
        if (image >= 0) wanted[size_t(image)] = 1;
      }
  }
  return wanted;
}

std::string label_of(const tinygltf::Image& image, size_t index) {
  return "image " + std::to_string(index) + " (" + image.name + ")";
}

std::string size_text(uint64_t width, uint64_t height) {
  return std::to_string(width) + " x " + std::to_string(height);
}

void check_budget(const Context& ctx, const std::string& label, uint64_t width, uint64_t height,
                  uint64_t& total) {
  total += width * height;
  if (total > ctx.max_pixels)
    ctx.fail(label + ": " + size_text(width, height) + " pixels; the images the model uses " +
             "would hold " + std::to_string(total) + " pixels, more than the budget of " +
             std::to_string(ctx.max_pixels >> 20) + " megapixels (--max-pixels)");
}

// stb through tinygltf. A PNG stb cannot decode is damaged: the file is refused. A picture
// stb cannot read at all (WebP, KTX2, an arithmetic-coded JPEG) only costs that texture.
void decode(Context& ctx, tinygltf::Image& image, size_t index, std::vector<unsigned char> bytes) {
  std::string error, warning;
  const std::string label = label_of(image, index);
  if (tinygltf::LoadImageData(&image, int(index), &error, &warning, 0, 0, bytes.data(),
                              int(bytes.size()), nullptr)) {
    if (!warning.empty()) ctx.warn(trimmed(warning));
    return;
  }
  const std::optional<PictureHeader> header = read_picture_header(bytes);
  if (header && std::string_view(header->format) == "PNG")
    ctx.fail(label + ": the PNG cannot be decoded (damaged): " + trimmed(error));
  ctx.warn(label + " could not be decoded: " + trimmed(error));
  image.image.clear();
  image.width = image.height = 0;
}

} // namespace

void decode_used_images(Context& ctx, EncodedImages& encoded) {
  tinygltf::Model& model = ctx.model;
  ctx.image_wanted = wanted_images(model);
  uint64_t total = 0;
  // Budget first, from the headers: nothing is decoded when the sum is already too large.
  for (size_t i = 0; i < model.images.size(); ++i) {
    if (!ctx.image_wanted[i] || !encoded.count(int(i))) continue;
    const std::optional<PictureHeader> header = read_picture_header(encoded[int(i)]);
    if (header)
      check_budget(ctx, label_of(model.images[i], i), header->width, header->height, total);
  }
  for (size_t i = 0; i < model.images.size(); ++i) {
    auto found = encoded.find(int(i));
    if (found == encoded.end()) continue;
    std::vector<unsigned char> bytes = std::move(found->second);
    encoded.erase(found);
    if (!ctx.image_wanted[i]) continue;
    const bool had_header = read_picture_header(bytes).has_value();
    decode(ctx, model.images[i], i, std::move(bytes));
    if (!had_header) // a format without a header we read: counted once decoded
      check_budget(ctx, label_of(model.images[i], i), uint64_t(std::max(0, model.images[i].width)),
                   uint64_t(std::max(0, model.images[i].height)), total);
  }
}

} // namespace gb::gltf_in

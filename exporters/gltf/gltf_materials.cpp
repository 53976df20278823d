// Materials, textures, images and samplers; skin families as KHR_materials_variants.
#include "exporters/gltf/gltf_steps.h"

#include <map>
#include <utility>

namespace gb::gltf {
namespace {

// Sampler filters: the engine draws models with linear filtering and mipmaps (none for
// NOMIPS textures), so the glTF samplers say the same.
enum : int { kLinear = 9729, kLinearMipmapLinear = 9987, kRepeat = 10497 };

// File-name-safe stem of an image name ("skin 1.bmp" -> "skin_1").
std::string safe_stem(const std::string& name) {
  std::string stem = name.substr(0, name.rfind('.'));
  if (stem.empty()) stem = "image";
  for (char& c : stem) {
    bool keep = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                c == '-' || c == '_';
    if (!keep) c = '_';
  }
  return stem;
}

class TextureTable {
public:
  TextureTable(Document& doc, const Scene& scene) : doc_(doc), scene_(scene) {}

  // The texture showing image `image`; masked images get their own PNG (alpha differs).
  int texture(int image, bool masked, bool mipmaps) {
    auto key = std::make_tuple(image, masked, mipmaps);
    if (auto found = textures_.find(key); found != textures_.end()) return found->second;
    Json texture = Json::object();
    texture["sampler"] = sampler(mipmaps);
    texture["source"] = gltf_image(image, masked);
    return textures_[key] = append(doc_, "textures", std::move(texture));
  }

private:
  int gltf_image(int image, bool masked) {
    auto key = std::make_pair(image, masked);
    if (auto found = images_.find(key); found != images_.end()) return found->second;
    const Image& source = scene_.images[size_t(image)];
    std::string stem = safe_stem(source.name) + (masked ? "_masked" : "");
    Json json = Json::object();
    json["name"] = stem;
    if (Json exact = exact_texture_extras(source); !exact.is_null()) json["extras"] = exact;
    doc_.images.push_back(ImageFile{stem + ".png", &source, masked, {}}); // encoded later
    return images_[key] = append(doc_, "images", std::move(json));
  }

  int sampler(bool mipmaps) {
    int& index = mipmaps ? mipmapped_ : plain_;
    if (index >= 0) return index;
    Json json = Json::object();
    json["magFilter"] = kLinear;
    json["minFilter"] = mipmaps ? kLinearMipmapLinear : kLinear;
    json["wrapS"] = kRepeat;
    json["wrapT"] = kRepeat;
    return index = append(doc_, "samplers", std::move(json));
  }

  Document& doc_;
  const Scene& scene_;
  std::map<std::tuple<int, bool, bool>, int> textures_;
  std::map<std::pair<int, bool>, int> images_;
  int mipmapped_ = -1, plain_ = -1;
};

Json flag_extras(const Material& material) {
  const uint32_t f = material.flags;
  return {{"texture", material.name},
          {"flags", f},
          {"flatshade", (f & kFlatshade) != 0},
          {"chrome", (f & kChrome) != 0},
          {"fullbright", (f & kFullbright) != 0},
          {"nomips", (f & kNoMips) != 0},
          {"additive", (f & kAdditive) != 0},
          {"masked", (f & kMasked) != 0}};
}

Json material_json(Document& doc, TextureTable& textures, const Scene& scene, const Material& m) {
  Json pbr = Json::object();
  const bool has_image = m.image >= 0 && size_t(m.image) < scene.images.size();
  if (has_image) {
    pbr["baseColorTexture"] = {
        {"index", textures.texture(m.image, m.flags & kMasked, !(m.flags & kNoMips))}};
  } else {
    pbr["baseColorFactor"] = {m.base_color.r, m.base_color.g, m.base_color.b, m.base_color.a};
  }
  // Half-Life shading has no metal; a rough dielectric is the closest neutral look.
  pbr["metallicFactor"] = 0.0;
  pbr["roughnessFactor"] = 1.0;
  Json json = Json::object();
  json["name"] = m.name;
  json["pbrMetallicRoughness"] = std::move(pbr);
  if (m.flags & kMasked) {
    json["alphaMode"] = "MASK";
    json["alphaCutoff"] = 0.5;
  } else if (m.flags & kAdditive) {
    json["alphaMode"] = "BLEND"; // glTF has no additive mode; extras.additive says what it was
  }
  if (m.flags & kFullbright) {
    json["extensions"] = {{"KHR_materials_unlit", Json::object()}};
    use_extension(doc, "KHR_materials_unlit");
  }
  json["extras"] = flag_extras(m);
  return json;
}

int family_count(const Scene& scene) {
  size_t count = 0;
  for (const TextureGroup& group : scene.game.texture_groups)
    count = std::max(count, group.families.size());
  return int(count);
}

} // namespace

void write_materials(Document& doc, const Scenes& scenes) {
  TextureTable textures(doc, scenes.source);
  for (const Material& material : scenes.source.materials)
    append(doc, "materials", material_json(doc, textures, scenes.source, material));
}

void write_variants(Document& doc, const Scene& scene) {
  const int families = family_count(scene);
  if (families < 2) return; // one family is no choice
  Json variants = Json::array();
  for (int f = 0; f < families; ++f) variants.push_back({{"name", "skin" + std::to_string(f)}});
  doc.root["extensions"]["KHR_materials_variants"] = {{"variants", std::move(variants)}};
  use_extension(doc, "KHR_materials_variants");
}

Json variant_mappings(const Scene& scene, int material) {
  const int families = family_count(scene);
  if (families < 2) return nullptr;
  // Material shown in each family: the slot's replacement in the group that lists it.
  std::vector<int> shown(size_t(families), material);
  bool replaced = false;
  for (const TextureGroup& group : scene.game.texture_groups) {
    if (group.families.empty()) continue;
    const auto& slots = group.families[0];
    for (size_t k = 0; k < slots.size(); ++k) {
      if (slots[k] != material) continue;
      replaced = true;
      for (size_t f = 0; f < group.families.size(); ++f)
        if (k < group.families[f].size()) shown[f] = group.families[f][k];
    }
  }
  if (!replaced) return nullptr;
  Json mappings = Json::array();
  std::vector<int> done;
  for (int target : shown) {
    if (target < 0 || size_t(target) >= scene.materials.size()) continue;
    if (std::find(done.begin(), done.end(), target) != done.end()) continue;
    done.push_back(target);
    Json list = Json::array();
    for (int f = 0; f < families; ++f)
      if (shown[size_t(f)] == target) list.push_back(f);
    mappings.push_back({{"material", target}, {"variants", std::move(list)}});
  }
  return {{"mappings", std::move(mappings)}};
}

} // namespace gb::gltf

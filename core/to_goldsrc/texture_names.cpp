#include "core/to_goldsrc/texture_names.h"

#include "core/strings.h"
#include "core/to_goldsrc/safe_names.h"

#include <algorithm>
#include <filesystem>

namespace gb {

namespace {

constexpr size_t kMaxTextureStem = 59; // 63 bytes with ".bmp", the field is char[64]

// An 8-bit .bmp texture (from a Half-Life model or a BMP beside an SMD) already has a name
// the engine and studiomdl take, spaces and brackets included: it keeps it, so that a model
// converted to glTF and back has its texture names back.
bool keeps_its_name(const Scene& scene, const Material& material) {
  const int image = material.image;
  if (image < 0 || size_t(image) >= scene.images.size() ||
      scene.images[size_t(image)].format != PixelFormat::Indexed8)
    return false;
  const std::string& name = material.name;
  const bool printable = std::all_of(name.begin(), name.end(), [](char c) {
    return c >= ' ' && c <= '~' && c != '"' && c != '/' && c != '\\';
  });
  return printable && name.size() <= kMaxTextureStem + 4 &&
         to_lower_ascii(name).ends_with(".bmp") && name.size() > 4;
}

} // namespace

void name_textures_for_goldsrc(Scene& scene) {
  std::vector<std::string> stems;
  for (const Material& material : scene.materials) {
    if (keeps_its_name(scene, material)) {
      stems.push_back(material.name.substr(0, material.name.size() - 4));
      continue;
    }
    std::string stem = material.name;
    // "skin.png" -> "skin.bmp"; other dots stay ("Material.001" is a Blender name).
    const std::string ext = to_lower_ascii(std::filesystem::path(stem).extension().string());
    for (const char* image_ext : {".bmp", ".png", ".jpg", ".jpeg", ".tga", ".webp"})
      if (ext == image_ext) stem = std::filesystem::path(stem).stem().string();
    stems.push_back(safe_name(stem, kMaxTextureStem, "texture"));
  }
  make_names_unique(stems, kMaxTextureStem);
  for (size_t i = 0; i < scene.materials.size(); ++i) {
    const std::string& name = scene.materials[i].name;
    const bool kept =
        keeps_its_name(scene, scene.materials[i]) && name.substr(0, name.size() - 4) == stems[i];
    if (!kept) scene.materials[i].name = stems[i] + ".bmp";
    const int image = scene.materials[i].image;
    if (image >= 0 && size_t(image) < scene.images.size())
      scene.images[size_t(image)].name = scene.materials[i].name;
  }
}

} // namespace gb

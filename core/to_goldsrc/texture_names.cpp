#include "core/to_goldsrc/texture_names.h"

#include "core/strings.h"
#include "core/to_goldsrc/safe_names.h"

#include <filesystem>

namespace gb {

namespace {
constexpr size_t kMaxTextureStem = 59; // 63 bytes with ".bmp", the field is char[64]
}

void name_textures_for_goldsrc(Scene& scene) {
  std::vector<std::string> stems;
  for (const Material& material : scene.materials) {
    std::string stem = material.name;
    // "skin.png" -> "skin.bmp"; other dots stay ("Material.001" is a Blender name).
    const std::string ext = to_lower_ascii(std::filesystem::path(stem).extension().string());
    for (const char* image_ext : {".bmp", ".png", ".jpg", ".jpeg", ".tga", ".webp"})
      if (ext == image_ext) stem = std::filesystem::path(stem).stem().string();
    stems.push_back(safe_name(stem, kMaxTextureStem, "texture"));
  }
  make_names_unique(stems, kMaxTextureStem);
  for (size_t i = 0; i < scene.materials.size(); ++i) {
    scene.materials[i].name = stems[i] + ".bmp";
    const int image = scene.materials[i].image;
    if (image >= 0 && size_t(image) < scene.images.size())
      scene.images[size_t(image)].name = scene.materials[i].name;
  }
}

} // namespace gb

#include "core/textures/scene_textures.h"

#include "core/textures/base_color.h"
#include "core/textures/resize.h"

#include <filesystem>

namespace gb {
namespace {

// One image of the result: a source image (with the factor of the materials using it), or
// a base-colour texture for material `material`.
struct Output {
  int source = -1;
  glm::vec4 factor{1.0f};
  int material = -1;
};

struct Plan {
  std::vector<Output> outputs;
  std::vector<int> output_of_material;
};

bool has_image(const Scene& scene, const Material& material) {
  return material.image >= 0 && size_t(material.image) < scene.images.size();
}

// The factor that takes part in the texels: none for images that are already Half-Life's.
glm::vec4 factor_of(const Scene& scene, const Material& material) {
  const bool indexed = scene.images[size_t(material.image)].format == PixelFormat::Indexed8;
  return indexed ? glm::vec4(1.0f) : material.base_color;
}

Plan plan_outputs(const Scene& scene) {
  Plan plan;
  plan.output_of_material.assign(scene.materials.size(), -1);
  for (size_t image = 0; image < scene.images.size(); ++image)
    for (size_t m = 0; m < scene.materials.size(); ++m) {
      const Material& material = scene.materials[m];
      if (material.image != int(image)) continue;
      const glm::vec4 factor = factor_of(scene, material);
      int found = -1;
      for (size_t o = 0; o < plan.outputs.size(); ++o)
        if (plan.outputs[o].source == int(image) && plan.outputs[o].factor == factor)
          found = int(o);
      if (found < 0) {
        found = int(plan.outputs.size());
        plan.outputs.push_back({int(image), factor, -1});
      }
      plan.output_of_material[m] = found;
    }
  for (size_t m = 0; m < scene.materials.size(); ++m)
    if (!has_image(scene, scene.materials[m])) {
      plan.output_of_material[m] = int(plan.outputs.size());
      plan.outputs.push_back({-1, scene.materials[m].base_color, int(m)});
    }
  return plan;
}

// "skin.png" -> "skin_2.png" for the second factor applied to one image.
std::string copy_name(const std::string& name, int copy) {
  const std::filesystem::path path(name);
  return path.stem().string() + "_" + std::to_string(copy) + path.extension().string();
}

std::string size_text(const Image& image) {
  return std::to_string(image.width) + "x" + std::to_string(image.height);
}

struct Made {
  Image image;
  bool quantized = false; // false: an Indexed8 image kept as it was
  bool masked = false;
  std::string report;
};

// The Rgba8 texture an output quantises: the source resized and multiplied by its factor,
// or a base-colour texture. `from` gets how the report names it.
Image texture_to_quantize(const Scene& scene, const Output& output, int max_size,
                          std::string* from) {
  if (output.source < 0) {
    Image rgba = base_color_image(output.factor, scene.materials[size_t(output.material)].name);
    *from = rgba.name + " (base colour) " + size_text(rgba);
    return rgba;
  }
  const Image& source = scene.images[size_t(output.source)];
  *from = source.name + " " + size_text(source);
  Image rgba = resize_to_power_of_two(source, max_size);
  if (output.factor != glm::vec4(1.0f)) rgba = multiply_base_color(rgba, output.factor);
  return rgba;
}

Made make_output(const Scene& scene, const Output& output, int copy,
                 const TextureOptions& options) {
  if (output.source >= 0 && scene.images[size_t(output.source)].format == PixelFormat::Indexed8) {
    const Image& kept = scene.images[size_t(output.source)];
    return {kept, false, false, kept.name + " " + size_text(kept) + ", 8-bit, kept"};
  }
  std::string line;
  Image rgba = texture_to_quantize(scene, output, options.max_size, &line);
  if (copy > 1) rgba.name = copy_name(rgba.name, copy);
  PaletteResult indexed = quantize_to_palette(rgba, options.palette);
  line += " -> " + size_text(indexed.image) + ", " + std::to_string(indexed.colors) +
          (indexed.colors == 1 ? " colour" : " colours");
  if (indexed.masked) line += ", masked";
  if (copy > 1) line += ", as " + rgba.name;
  return {std::move(indexed.image), true, indexed.masked, line};
}

} // namespace

void make_textures_indexed(Scene& scene, const TextureOptions& options,
                           std::vector<std::string>* report) {
  const Plan plan = plan_outputs(scene);
  std::vector<Made> made;
  std::vector<int> copies_of_source(scene.images.size(), 0);
  for (const Output& output : plan.outputs) {
    const int copy = output.source >= 0 ? ++copies_of_source[size_t(output.source)] : 1;
    made.push_back(make_output(scene, output, copy, options));
    if (report) report->push_back(made.back().report);
  }
  for (size_t m = 0; m < scene.materials.size(); ++m) {
    Material& material = scene.materials[m];
    const Made& result = made[size_t(plan.output_of_material[m])];
    material.image = plan.output_of_material[m];
    if (!result.quantized) continue;
    material.flags = result.masked ? material.flags | kMasked : material.flags & ~uint32_t(kMasked);
  }
  scene.images.clear();
  for (Made& result : made) scene.images.push_back(std::move(result.image));
}

} // namespace gb

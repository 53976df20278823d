#include "exporters/gltf/gltf_writer.h"

#include "core/coordinates.h"
#include "core/error.h"
#include "exporters/gltf/gltf_container.h"
#include "exporters/gltf/gltf_steps.h"

#include <algorithm>
#include <cctype>

namespace gb {
namespace {

std::string lower_extension(const std::filesystem::path& output) {
  std::string ext = output.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return char(std::tolower(c)); });
  return ext;
}

// The input with the caller's unit, then in glTF's Y-up metres.
Scene converted_copy(const Scene& source, double scale) {
  Scene copy = source;
  copy.coordinates.metres_per_unit = scale;
  convert_coordinates(copy, CoordinateSystem{UpAxis::Y, 1.0});
  return copy;
}

gltf::Json asset_json() {
  return {{"generator", "goldbridge"}, {"version", "2.0"}};
}

gltf::Document build_document(const Scene& source, const Scene& converted,
                              const GltfWriteOptions& options) {
  gltf::Scenes scenes{source, converted, options};
  gltf::Document doc;
  doc.root["asset"] = asset_json();
  const int skeleton = gltf::write_skeleton(doc, scenes);
  const int skin = gltf::write_skin(doc, scenes, skeleton);
  gltf::write_materials(doc, scenes);
  gltf::write_variants(doc, source);
  std::vector<int> meshes = gltf::write_meshes(doc, scenes);
  std::vector<int> roots = gltf::write_mesh_nodes(doc, scenes, meshes, skin);
  if (skeleton >= 0) roots.insert(roots.begin(), skeleton);
  gltf::write_animations(doc, scenes);
  gltf::Json scene = gltf::Json::object();
  scene["name"] = source.game.model_name.empty() ? std::string("scene") : source.game.model_name;
  if (!roots.empty()) scene["nodes"] = roots;
  scene["extras"] = {{"goldbridge", gltf::game_data_extras(source)}};
  doc.root["scene"] = 0;
  gltf::append(doc, "scenes", std::move(scene));
  return doc;
}

} // namespace

void write_gltf(const Scene& scene, const std::filesystem::path& output,
                const GltfWriteOptions& options) {
  const std::string ext = lower_extension(output);
  if (ext != ".glb" && ext != ".gltf")
    fail_in_file(output.string(), "glTF output must end in .glb or .gltf, not '" + ext + "'");
  Scene source = scene;
  source.coordinates.metres_per_unit = options.scale;
  const Scene converted = converted_copy(scene, options.scale);
  gltf::Document doc = build_document(source, converted, options);
  if (ext == ".glb")
    gltf::write_glb(doc, output);
  else
    gltf::write_gltf_files(doc, output);
}

} // namespace gb

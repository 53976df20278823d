#include "exporters/gltf/gltf_writer.h"

#include "core/coordinates.h"
#include "core/error.h"
#include "exporters/gltf/gltf_container.h"
#include "exporters/gltf/gltf_png.h"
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

// What the steps read in glTF's Y-up metres (gltf_steps.h): the input's bones, meshes and game
// data with the caller's unit, converted. Animations and images stay out of the copy.
Scene converted_copy(const Scene& source, double scale) {
  Scene copy;
  copy.coordinates = CoordinateSystem{source.coordinates.up, scale};
  copy.bones = source.bones;
  copy.meshes = source.meshes;
  copy.game = source.game;
  convert_coordinates(copy, CoordinateSystem{UpAxis::Y, 1.0});
  return copy;
}

gltf::Json asset_json() {
  return {{"generator", "goldbridge"}, {"version", "2.0"}};
}

// The one scene: its root nodes, and the game data as extras.
std::string scenes_json(const Scene& source, const std::vector<int>& roots,
                        const GltfWriteOptions& options) {
  std::string text;
  gltf::JsonWriter w(text);
  w.begin_array();
  w.begin_object();
  w.member("name", source.game.model_name.empty() ? "scene" : source.game.model_name);
  if (!roots.empty()) {
    w.key("nodes");
    w.begin_array();
    for (int root : roots) w.value(root);
    w.end_array();
  }
  w.key("extras");
  w.begin_object();
  w.key("goldbridge");
  gltf::game_data_extras(w, source, options.scale);
  w.end_object();
  w.end_object();
  w.end_array();
  return text;
}

gltf::Document build_document(const Scene& source, const Scene& converted,
                              const GltfWriteOptions& options) {
  gltf::Scenes scenes{source, converted, options};
  gltf::Document doc;
  doc.root["asset"] = asset_json();
  const int skeleton = gltf::write_skeleton(doc, scenes);
  const int skin = gltf::write_skin(doc, scenes, skeleton);
  gltf::write_materials(doc, scenes);
  gltf::PngEncoding pngs = gltf::start_png_encoding(doc.images, options.texture_thread);
  gltf::write_variants(doc, source);
  std::vector<int> meshes = gltf::write_meshes(doc, scenes);
  std::vector<int> roots = gltf::write_mesh_nodes(doc, scenes, meshes, skin);
  if (skeleton >= 0) roots.insert(roots.begin(), skeleton);
  gltf::write_animations(doc, scenes);
  doc.root["scene"] = 0;
  doc.text_members.push_back({"scenes", scenes_json(source, roots, options)});
  gltf::finish_png_encoding(pngs, doc.images);
  return doc;
}

} // namespace

void write_gltf(const Scene& scene, const std::filesystem::path& output,
                const GltfWriteOptions& options) {
  const std::string ext = lower_extension(output);
  if (ext != ".glb" && ext != ".gltf")
    fail_in_file(output.string(), "glTF output must end in .glb or .gltf, not '" + ext + "'");
  const Scene converted = converted_copy(scene, options.scale);
  gltf::Document doc = build_document(scene, converted, options);
  if (ext == ".glb")
    gltf::write_glb(doc, output);
  else
    gltf::write_gltf_files(doc, output);
}

} // namespace gb

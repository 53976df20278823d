#include "cli/load_scene.h"

#include "cli/input_kinds.h"

#include "core/coordinates.h"
#include "core/error.h"
#include "core/file_source.h"
#include "core/files.h"
#include "core/strings.h"
#include "importers/assimp/assimp_reader.h"
#include "importers/bmp/bmp_reader.h"
#include "importers/gltf/gltf_reader.h"
#include "importers/mdl/mdl_reader.h"
#include "importers/mdl/mdl_to_scene.h"
#include "importers/qc/qc_reader.h"
#include "importers/smd/smd_reader.h"

namespace gb::cli {

std::string extension_of(const std::filesystem::path& path) {
  return to_lower_ascii(path.extension().string());
}

static Scene scene_of_image(const std::filesystem::path& path) {
  Scene scene;
  scene.images.push_back(read_bmp(path));
  Material material;
  material.name = path.filename().string();
  material.image = 0;
  scene.materials.push_back(material);
  return scene;
}

static Scene scene_of_model(const std::filesystem::path& path) {
  DiskFileSource disk;
  std::vector<std::string> warnings;
  Scene scene = mdl_to_scene(read_mdl(path, disk, &warnings), path.string());
  scene.warnings.insert(scene.warnings.begin(), warnings.begin(), warnings.end());
  return scene;
}

// glTF, FBX and OBJ come in Y-up metres; everything downstream works in Half-Life units (Z up,
// inches by default).
static Scene in_half_life_units(Scene scene, const LoadOptions& options) {
  convert_coordinates(scene, CoordinateSystem{UpAxis::Z, options.metres_per_unit});
  return scene;
}

static bool is_assimp_format(const std::string& ext) {
  return ext == ".obj" || ext == ".fbx" || ext == ".dae";
}

bool is_modern_format(const std::filesystem::path& path) {
  const std::string ext = extension_of(path);
  return ext == ".glb" || ext == ".gltf" || is_assimp_format(ext);
}

Scene load_scene(const std::filesystem::path& path, const LoadOptions& options) {
  const std::string ext = extension_of(path);
  // Every file is read through read_file, which tells its kind from its first bytes before
  // its size and the rest (cli/input_kinds.h); main installs the checks, this for other users.
  install_input_kind_checks();
  if (ext == ".smd") {
    SmdReadOptions smd;
    smd.max_triangles = options.max_triangles_per_mesh;
    smd.limit_what = "the limit of one Half-Life submodel";
    smd.count_only = options.triangle_count != nullptr;
    smd.triangle_count = options.triangle_count;
    return read_smd(path, smd);
  }
  if (ext == ".qc") {
    QcReadOptions qc;
    qc.max_triangles_per_mesh = options.max_triangles_per_mesh;
    return read_qc(path, qc);
  }
  if (ext == ".bmp") return scene_of_image(path);
  if (ext == ".mdl") return scene_of_model(path);
  if (ext == ".glb" || ext == ".gltf") {
    GltfReadOptions gltf;
    gltf.fps = options.fps;
    gltf.up = options.up;
    gltf.allow_outside_files = options.allow_outside_files;
    gltf.max_pixels = options.max_pixels;
    return in_half_life_units(read_gltf(path, nullptr, gltf), options);
  }
  if (is_assimp_format(ext)) {
    AssimpReadOptions assimp;
    assimp.fps = options.fps;
    assimp.allow_outside_files = options.allow_outside_files;
    assimp.max_pixels = options.max_pixels;
    return in_half_life_units(read_assimp(path, nullptr, assimp), options);
  }
  fail_in_file(path.string(),
               "unsupported input type '" + ext +
                   "' (goldbridge reads .qc, .smd, .bmp, .mdl, .glb, .gltf, .obj, .fbx and .dae)");
}

} // namespace gb::cli

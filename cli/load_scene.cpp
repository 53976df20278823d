#include "cli/load_scene.h"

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

// Where the first line that is neither blank nor a `//` comment ends (or where `head` cuts
// it, when enough of its first word is there), after a UTF-8 byte order mark: npos when
// `head` does not tell.
static size_t first_content_line_end(std::string_view head, bool whole_file, size_t* start) {
  size_t at = head.rfind("\xEF\xBB\xBF", 0) == 0 ? 3 : 0;
  while (at < head.size()) {
    size_t end = head.find('\n', at);
    const bool cut = end == std::string_view::npos && !whole_file;
    if (end == std::string_view::npos) end = head.size();
    const size_t first = head.find_first_not_of(" \t\r", at);
    if (first < end && head.compare(first, 2, "//") != 0) {
      if (cut && end - first < 8) return std::string_view::npos;
      *start = first;
      return end;
    }
    if (cut) return std::string_view::npos;
    at = end + 1;
  }
  return std::string_view::npos;
}

// The kind of file, from its first bytes, before its size and the rest of it: a 2 GB file of
// zeros named .mdl or .smd is refused at once instead of after seconds and gigabytes. The
// message is the reader's own, run on those first bytes.
static void check_kind_first(const std::filesystem::path& path, const std::string& ext) {
  if (ext == ".mdl") {
    const std::string head = read_file_head(path, 8);
    if (head.size() < 8 || head.compare(0, 8, std::string("IDST\x0A\0\0\0", 8)) != 0)
      parse_mdl(head, {}, {}, path.string()); // throws: too small, or the wrong ident/version
  }
  if (ext == ".smd") {
    constexpr size_t kHead = 4096;
    const std::string head = read_file_head(path, kHead);
    size_t start = 0;
    const size_t end = first_content_line_end(head, head.size() < kHead, &start);
    if (end == std::string::npos) return;
    const std::string word = head.substr(start, std::min<size_t>(end, start + 8) - start);
    if (to_lower_ascii(word).rfind("version", 0) != 0 ||
        (word.size() > 7 && uint8_t(word[7]) > ' '))
      parse_smd(std::string_view(head).substr(0, end), path.string()); // throws at that line
  }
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
  check_kind_first(path, ext);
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

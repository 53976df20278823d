// Texture loading after the whole QC is read (studiomdl loads them after parsing too, so a
// $cdtexture anywhere applies): each material's BMP is looked up in the $cdtexture folders in
// order (without any: the $cd folder, then the folder of the SMD that used it).
#include "core/files.h"
#include "core/strings.h"
#include "importers/bmp/bmp_reader.h"
#include "importers/qc/qc_reader_state.h"

namespace gb::qc {

namespace fs = std::filesystem;

namespace {

std::vector<std::string> candidate_names(const std::string& texture) {
  std::vector<std::string> names{texture};
  // Lenient: a texture written without its extension ("skin") is looked up as skin.bmp too.
  if (!to_lower_ascii(texture).ends_with(".bmp")) names.push_back(texture + ".bmp");
  return names;
}

std::optional<fs::path> find_texture(const ReaderState& state, const MaterialOrigin& origin,
                                     const std::string& texture, std::vector<fs::path>* tried) {
  std::vector<fs::path> dirs;
  for (const auto& dir : state.cdtextures) dirs.push_back(state.qc_dir / normalize_separators(dir));
  if (dirs.empty()) {
    dirs.push_back(state.qc_dir / normalize_separators(state.cd.value_or(".")));
    if (!origin.smd_dir.empty()) dirs.push_back(origin.smd_dir);
  }
  for (const auto& dir : dirs) {
    for (const auto& name : candidate_names(texture)) {
      if (auto found = state.files->find(dir, name)) return found;
      tried->push_back((dir / normalize_separators(name)).lexically_normal());
    }
  }
  return std::nullopt;
}

[[noreturn]] void fail_missing(const MaterialOrigin& origin, const std::string& texture,
                               const std::vector<fs::path>& tried) {
  std::string text = "cannot find texture '" + texture + "'";
  if (!origin.smd.empty()) text += " used by " + origin.smd;
  text += " (tried";
  for (const auto& path : tried) text += " " + path.string();
  text += ")";
  fail_at_line(origin.where.file, origin.where.line, origin.where.column, text);
}

} // namespace

void load_textures(ReaderState& state) {
  std::map<std::string, int> image_by_path;
  for (size_t m = 0; m < state.scene.materials.size(); ++m) {
    Material& material = state.scene.materials[m];
    const MaterialOrigin& origin = state.material_origins[m];
    std::vector<fs::path> tried;
    auto found = find_texture(state, origin, material.name, &tried);
    if (!found) fail_missing(origin, material.name, tried);
    const std::string key = found->lexically_normal().string();
    auto it = image_by_path.find(key);
    if (it == image_by_path.end()) {
      Image image = parse_bmp(state.files->read(*found), found->string());
      image.name = found->filename().string(); // the file's own spelling
      state.scene.images.push_back(std::move(image));
      it = image_by_path.emplace(key, int(state.scene.images.size()) - 1).first;
    }
    material.image = it->second;
  }
}

} // namespace gb::qc

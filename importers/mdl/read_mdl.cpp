// Finding a model's companion files next to it: nameT.mdl and nameNN.mdl.
#include "importers/mdl/mdl_reader.h"

#include "core/error.h"
#include "formats/mdl/mdl_layout.h"

#include <cstring>

namespace gb {

namespace fs = std::filesystem;

namespace {

// Two-digit group numbers: the engine and the tools build "<stem>NN.mdl".
constexpr int kMaxGroupFiles = 99;

struct Loaded {
  std::string name;
  std::string bytes;
};

Loaded load_companion(const fs::path& dir, const std::string& wanted, const FileSource& files) {
  const std::optional<fs::path> found = files.find(dir, wanted);
  if (!found) return Loaded{(dir / wanted).string(), {}};
  Loaded loaded{found->string(), files.read(*found)};
  // Empty bytes mean "not there" to parse_mdl_files; a file that is there but empty is damage.
  if (loaded.bytes.empty()) fail_at_byte(loaded.name, 0, "the file is empty (0 bytes)");
  return loaded;
}

// The few header fields that say which companions to look for; zero when the file is too
// short or not IDST (parse_mdl_files then reports it properly).
mdl::Header peek_header(const std::string& data) {
  mdl::Header header{};
  if (data.size() >= sizeof(header)) std::memcpy(&header, data.data(), sizeof(header));
  if (header.id != mdl::kIdentStudio) header = mdl::Header{};
  return header;
}

} // namespace

compiled::Model read_mdl(const fs::path& path, const FileSource& files,
                         std::vector<std::string>* warnings) {
  const std::string main = files.read(path);
  const mdl::Header header = peek_header(main);
  const fs::path dir = path.parent_path().empty() ? fs::path(".") : path.parent_path();
  const std::string stem = path.stem().string();
  Loaded textures;
  if (header.id == mdl::kIdentStudio && (header.numtextures == 0 || header.textureindex == 0))
    textures = load_companion(dir, stem + "T.mdl", files);
  std::vector<Loaded> groups;
  for (int g = 1; g < header.numseqgroups && g <= kMaxGroupFiles; ++g) {
    const std::string number = (g < 10 ? "0" : "") + std::to_string(g);
    groups.push_back(load_companion(dir, stem + number + ".mdl", files));
  }
  MdlSources sources{{path.string(), main}, {textures.name, textures.bytes}, {}};
  if (textures.name.empty()) sources.textures.name = (dir / (stem + "T.mdl")).string();
  for (const Loaded& g : groups) sources.groups.push_back(MdlFileData{g.name, g.bytes});
  return parse_mdl_files(sources, warnings);
}

} // namespace gb

// The top of the MDL reader: identifies each file (IDST / IDSQ, version 10, `length`), then
// reads the parts (textures before geometry, so that mesh skin slots can be checked).
#include "importers/mdl/mdl_reader.h"

#include "core/error.h"
#include "importers/mdl/mdl_parts.h"

#include <cstring>
#include <memory>

namespace gb {

namespace {

using mdl_read::Bytes;
using mdl_read::Field;

std::string ident_text(int32_t ident) {
  std::string text;
  for (int i = 0; i < 4; ++i) {
    const char c = char((uint32_t(ident) >> (8 * i)) & 0xFF);
    text += (c >= 32 && c < 127) ? c : '?';
  }
  return text;
}

// What a wrong ident/version probably is, for the message.
std::string guess_format(int32_t ident, int32_t version) {
  if (ident == mdl::kIdentStudio && version >= 44) return " (a Source engine model)";
  if (ident == mdl::kIdentStudio) return " (not the GoldSrc version)";
  const std::string text = ident_text(ident);
  if (text == "IDPO") return " (a Quake model)";
  if (text == "IDP2") return " (a Quake 2 model)";
  if (text == "MDL7" || text == "MDL5") return " (a 3D GameStudio model)";
  return "";
}

// Checks ident, version and `length`; returns the bytes up to `length`.
std::string_view checked_file(std::string_view data, const std::string& name, int32_t want_ident,
                              int64_t header_size, std::vector<std::string>* warnings) {
  int32_t ident = 0, version = 0;
  if (data.size() < 8)
    fail_at_byte(name, 0,
                 "too small for a model header (" + std::to_string(data.size()) + " bytes)");
  std::memcpy(&ident, data.data(), 4);
  std::memcpy(&version, data.data() + 4, 4);
  if (ident == mdl::kIdentSequence && want_ident == mdl::kIdentStudio)
    fail_at_byte(name, 0, "ident IDSQ: this is a sequence group file, open the main model");
  if (ident != want_ident || version != mdl::kVersion)
    fail_at_byte(name, ident != want_ident ? 0 : 4,
                 "ident '" + ident_text(ident) + "' version " + std::to_string(version) +
                     guess_format(ident, version) + ": not a GoldSrc studio model file ('" +
                     ident_text(want_ident) + "' version 10)");
  if (int64_t(data.size()) < header_size)
    fail_at_byte(name, 0,
                 "the header needs " + std::to_string(header_size) + " bytes, the file has " +
                     std::to_string(data.size()));
  int32_t length = 0;
  std::memcpy(&length, data.data() + 72, 4);
  if (length < header_size || length > int64_t(data.size()))
    fail_at_byte(name, 72,
                 "length = " + std::to_string(length) + " but the file has " +
                     std::to_string(data.size()) + " bytes (truncated or not a model)");
  if (length < int64_t(data.size()) && warnings)
    warnings->push_back(name + ": " + std::to_string(data.size() - size_t(length)) +
                        " bytes after `length` (" + std::to_string(length) + ") ignored");
  return data.substr(0, size_t(length));
}

void read_companion_textures(const MdlSources& sources, compiled::Model& model,
                             std::vector<std::string>* warnings) {
  if (sources.textures.bytes.empty()) {
    if (warnings)
      warnings->push_back(sources.main.name + ": textures are external but " +
                          sources.textures.name + " was not found");
    return;
  }
  const Bytes file(checked_file(sources.textures.bytes, sources.textures.name, mdl::kIdentStudio,
                                sizeof(mdl::Header), warnings),
                   sources.textures.name);
  mdl_read::read_textures(file, mdl_read::read_studio_header(file), model);
}

// Group files by group number (index 0 unused), each checked as IDSQ version 10.
std::vector<std::unique_ptr<Bytes>> group_bytes(const MdlSources& sources,
                                                std::vector<std::string>* warnings) {
  std::vector<std::unique_ptr<Bytes>> groups(sources.groups.size() + 1);
  for (size_t g = 0; g < sources.groups.size(); ++g) {
    const MdlFileData& data = sources.groups[g];
    if (data.bytes.empty()) continue;
    groups[g + 1] = std::make_unique<Bytes>(checked_file(data.bytes, data.name, mdl::kIdentSequence,
                                                         sizeof(mdl::SequenceHeader), warnings),
                                            data.name);
  }
  return groups;
}

} // namespace

compiled::Model parse_mdl_files(const MdlSources& sources, std::vector<std::string>* warnings) {
  const Bytes main(checked_file(sources.main.bytes, sources.main.name, mdl::kIdentStudio,
                                sizeof(mdl::Header), warnings),
                   sources.main.name);
  const mdl::Header header = mdl_read::read_studio_header(main);
  compiled::Model model;
  model.name = mdl_read::fixed_name(header.name);
  model.eye_position = glm::vec3(header.eyeposition.x, header.eyeposition.y, header.eyeposition.z);
  model.min = glm::vec3(header.min.x, header.min.y, header.min.z);
  model.max = glm::vec3(header.max.x, header.max.y, header.max.z);
  model.bbmin = glm::vec3(header.bbmin.x, header.bbmin.y, header.bbmin.z);
  model.bbmax = glm::vec3(header.bbmax.x, header.bbmax.y, header.bbmax.z);
  model.flags = header.flags;
  if (model.name.empty() && header.numbones == 0 && header.numbodyparts == 0 && warnings)
    warnings->push_back(sources.main.name +
                        ": no name, bones or body parts: a texture-only file (if this is a "
                        "nameT.mdl, open the main model)");
  mdl_read::read_skeleton(main, header, model);
  const auto groups = group_bytes(sources, warnings);
  std::vector<const Bytes*> group_views;
  for (const auto& g : groups) group_views.push_back(g.get());
  mdl_read::read_sequences(main, header, group_views, model);
  // Textures before geometry, so that mesh skin slots can be checked against the table.
  model.external_textures = header.numtextures == 0 || header.textureindex == 0;
  if (model.external_textures)
    read_companion_textures(sources, model, warnings);
  else
    mdl_read::read_textures(main, header, model);
  mdl_read::read_geometry(main, header, model);
  return model;
}

compiled::Model parse_mdl(std::string_view main, std::string_view textures_file,
                          std::vector<std::string_view> group_files, const std::string& file_name,
                          std::vector<std::string>* warnings) {
  const std::filesystem::path path(file_name);
  const std::string stem = (path.parent_path() / path.stem()).string();
  MdlSources sources{{file_name, main}, {stem + "T.mdl", textures_file}, {}};
  for (size_t g = 0; g < group_files.size(); ++g) {
    const std::string number = (g + 1 < 10 ? "0" : "") + std::to_string(g + 1);
    sources.groups.push_back(MdlFileData{stem + number + ".mdl", group_files[g]});
  }
  return parse_mdl_files(sources, warnings);
}

} // namespace gb

// GoldSrc studio model reader (IDST version 10, mdl-v10.md): name.mdl with its companions
// nameT.mdl (external textures) and nameNN.mdl (demand-loaded sequence groups) into
// compiled::Model, the model in engine terms that the compiler also produces.
//
// Every offset and count is checked against the file before use; malformed input throws
// gb::Error "file: byte N: field = value: what is wrong", N being where the field is stored.
// Accepted quirks (each gives a warning): bytes after `length`, texture files shipped next to
// models with embedded textures (ignored), missing unused companions, names without NUL.
#pragma once

#include "core/file_source.h"
#include "formats/mdl/compiled_model.h"

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace gb {

// One file's bytes and the name messages use for it; empty bytes = not available.
struct MdlFileData {
  std::string name;
  std::string_view bytes;
};

struct MdlSources {
  MdlFileData main;
  MdlFileData textures;            // nameT.mdl, used when the main file has no textures
  std::vector<MdlFileData> groups; // groups[g - 1] = nameNN.mdl of sequence group g
};

compiled::Model parse_mdl_files(const MdlSources& sources, std::vector<std::string>* warnings);

// Same, naming the companions "<stem>T.mdl" and "<stem>NN.mdl" beside `file_name`;
// group_files[g - 1] holds group g (empty view = not available).
compiled::Model parse_mdl(std::string_view main, std::string_view textures_file,
                          std::vector<std::string_view> group_files, const std::string& file_name,
                          std::vector<std::string>* warnings = nullptr);

// Reads `path` and finds its companions next to it through `files` (case-insensitively, so
// "b_sentryt.mdl" serves "b_sentry.mdl"): the texture file when the main file holds no
// textures (numtextures == 0 or textureindex == 0), and "<stem>01.mdl" ... for each sequence
// group >= 1. A group file that a sequence needs but that is missing is an error.
compiled::Model read_mdl(const std::filesystem::path& path, const FileSource& files,
                         std::vector<std::string>* warnings = nullptr);

} // namespace gb

// QC reader: tokenizes like studiomdl (studiomdl-behaviour.md §3) plus `/* */` comments, runs
// every command of the SDK guide's listing, resolves $cd / $cdtexture / $include relative to
// the QC's folder with case-insensitive lookup, and loads the SMDs and 8-bit BMPs into one
// scene (bones merged by name across reference SMDs, as studiomdl's union does before pruning).
#pragma once

#include "core/file_source.h"
#include "core/scene.h"

#include <filesystem>

namespace gb {

struct QcReadOptions {
  const FileSource* files = nullptr; // nullptr = the disk
  bool load_textures = true;         // false: materials without images (info, tests)
  // studiomdl -i: a bone whose parent differs between SMDs keeps its first parent (warning)
  // instead of failing with "illegal parent bone replacement".
  bool ignore_parent_errors = false;
  // A reference SMD with more triangles is refused at the triangle that breaks the limit
  // (the compiler's limit of one submodel, given by compile); 0 = no limit (info).
  size_t max_triangles_per_mesh = 0;
};

// Throws gb::Error("file:line:column: what") for malformed QC, a missing SMD/BMP/include, an
// include cycle, or a bad SMD. Unknown commands become warnings with file:line.
Scene read_qc(const std::filesystem::path& qc_path, const QcReadOptions& options = {});

} // namespace gb

// QC writer: a QC that reproduces the scene's game data, with one reference SMD per mesh, one
// animation SMD per animation and one 8-bit BMP per image written beside it, so that
// `goldbridge compile` (and Valve's studiomdl) accept the result.
#pragma once

#include "core/scene.h"
#include "exporters/smd/smd_writer.h"

#include <filesystem>
#include <string>
#include <vector>

namespace gb {

struct QcWriteOptions {
  SmdWriteOptions smd;
  // Receives "renamed bone ..." for each name the compiler would refuse (replaced in the
  // written sources); nullptr = not reported.
  std::vector<std::string>* messages = nullptr;
};

// Writes <qc_path> and its companions into qc_path's folder (each file atomically, the whole
// set refused before anything is written: write_files_atomic). File names are made unique and
// safe; a QC read back with read_qc gives an equal scene.
void write_qc_project(const Scene& scene, const std::filesystem::path& qc_path,
                      const QcWriteOptions& options = {});

} // namespace gb

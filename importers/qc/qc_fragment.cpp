#include "importers/qc/qc_fragment.h"

#include "importers/qc/qc_reader_state.h"

namespace gb {

void apply_qc_fragment(Scene& scene, const std::filesystem::path& fragment,
                       const FileSource* files) {
  DiskFileSource disk;
  qc::ReaderState state;
  state.files = files ? files : &disk;
  state.fragment = true;
  state.qc_dir = fragment.parent_path();
  if (state.qc_dir.empty()) state.qc_dir = ".";
  state.scene = std::move(scene);
  state.material_origins.resize(state.scene.materials.size());
  std::vector<std::string> warnings;
  QcTokenizer in(*state.files, fragment, state.qc_dir, &warnings);
  qc::run_commands(state, in);
  scene = std::move(state.scene);
  scene.warnings.insert(scene.warnings.end(), warnings.begin(), warnings.end());
}

} // namespace gb

// `goldbridge batch`: what the walked tree says about each file, without parsing any model.
//
// Rules (README, "batch"):
// - Companions are parts of their model, never inputs: an .mdl whose ident is IDSQ (a
//   sequence-group file), <stem>T.mdl / <stem>t.mdl holding no bones next to <stem>.mdl, and
//   <stem>NN.mdl next to <stem>.mdl. Textures, .bin, .qci and .mtl are not input kinds at all.
// - An .smd is a QC's source, not an input, when a .qc lies in its folder or above it, or
//   anywhere in the same top-level project folder of IN_DIR: real trees keep shared SMDs in
//   sibling folders (models/x/x.qc uses ../../shared_anims/idle.smd). Reading every QC would
//   be exact but loads every SMD and BMP before the first conversion starts.
// - A QC's sources are every file of its top-level project folder (the whole tree for a QC
//   directly in IN_DIR); an .mdl's are itself and its companions; a .gltf's or .obj's are the
//   files of its folder and below (.bin, textures, .mtl); other inputs are just the file.
#pragma once

#include "cli/batch_plan.h"

#include <map>
#include <set>
#include <string>

namespace gb::cli {

// "a/b" for "a/b/x.qc", "" for "x.qc".
std::string folder_of(const std::string& path);

class TreeIndex {
public:
  TreeIndex(const std::filesystem::path& root, const std::vector<TreeFile>& files);

  bool is_mdl_companion(const std::string& path) const;
  bool is_claimed_smd(const std::string& path) const;
  std::filesystem::file_time_type newest_source(const std::string& path) const;

private:
  bool has_sibling(const std::string& folder, const std::string& lower_name) const;
  std::filesystem::file_time_type newest_below(const std::string& folder) const;

  std::filesystem::path root_;
  std::map<std::string, std::filesystem::file_time_type> mtime_;
  std::map<std::string, std::set<std::string>> lower_names_; // folder -> lower-case names
  std::map<std::string, std::filesystem::file_time_type> newest_below_;
  std::set<std::string> qc_folders_;
  std::set<std::string> qc_projects_;
};

} // namespace gb::cli

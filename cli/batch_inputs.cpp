#include "cli/batch_inputs.h"

#include "core/strings.h"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <fstream>

namespace gb::cli {

namespace fs = std::filesystem;

namespace {

std::string name_of(const std::string& path) {
  size_t slash = path.rfind('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

std::string lower_extension(const std::string& path) {
  return to_lower_ascii(fs::path(name_of(path)).extension().string());
}

// "models" for "models/x/x.qc", "" for a file directly in IN_DIR.
std::string project_of(const std::string& path) {
  size_t slash = path.find('/');
  return slash == std::string::npos ? std::string() : path.substr(0, slash);
}

// The folder and every folder above it, up to "" (IN_DIR itself).
std::vector<std::string> self_and_ancestors(std::string folder) {
  std::vector<std::string> out{folder};
  while (!folder.empty()) {
    folder = folder_of(folder);
    out.push_back(folder);
  }
  return out;
}

// The first 144 bytes of a studio header: ident at 0, numbones at 140 (mdl-v10.md).
std::string header_bytes(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::string bytes(144, '\0');
  in.read(bytes.data(), std::streamsize(bytes.size()));
  bytes.resize(size_t(std::max<std::streamsize>(in.gcount(), 0)));
  return bytes;
}

int32_t numbones_of(const std::string& header) {
  if (header.size() < 144) return -1;
  uint32_t value = 0;
  for (int i = 3; i >= 0; --i) value = (value << 8) | uint8_t(header[size_t(140 + i)]);
  return int32_t(value);
}

bool ends_with_two_digits(const std::string& stem) {
  return stem.size() > 2 && std::isdigit(uint8_t(stem[stem.size() - 1])) &&
         std::isdigit(uint8_t(stem[stem.size() - 2]));
}

} // namespace

std::string folder_of(const std::string& path) {
  size_t slash = path.rfind('/');
  return slash == std::string::npos ? std::string() : path.substr(0, slash);
}

TreeIndex::TreeIndex(const fs::path& root, const std::vector<TreeFile>& files) : root_(root) {
  for (const TreeFile& file : files) {
    mtime_[file.path] = file.mtime;
    const std::string folder = folder_of(file.path);
    lower_names_[folder].insert(to_lower_ascii(name_of(file.path)));
    for (const std::string& above : self_and_ancestors(folder)) {
      auto [it, inserted] = newest_below_.emplace(above, file.mtime);
      if (!inserted) it->second = std::max(it->second, file.mtime);
    }
    if (lower_extension(file.path) == ".qc") {
      qc_folders_.insert(folder);
      qc_projects_.insert(project_of(file.path));
    }
  }
}

bool TreeIndex::has_sibling(const std::string& folder, const std::string& lower_name) const {
  auto it = lower_names_.find(folder);
  return it != lower_names_.end() && it->second.count(lower_name) > 0;
}

fs::file_time_type TreeIndex::newest_below(const std::string& folder) const {
  auto it = newest_below_.find(folder);
  return it == newest_below_.end() ? fs::file_time_type{} : it->second;
}

bool TreeIndex::is_mdl_companion(const std::string& path) const {
  const std::string header = header_bytes(root_ / path);
  if (header.compare(0, 4, "IDSQ") == 0) return true;
  const std::string folder = folder_of(path);
  const std::string stem = to_lower_ascii(fs::path(name_of(path)).stem().string());
  // A texture file holds no bones; checking that keeps "cat.mdl" next to "ca.mdl" an input.
  if (stem.size() > 1 && stem.back() == 't' && numbones_of(header) == 0 &&
      has_sibling(folder, stem.substr(0, stem.size() - 1) + ".mdl"))
    return true;
  return ends_with_two_digits(stem) &&
         has_sibling(folder, stem.substr(0, stem.size() - 2) + ".mdl");
}

bool TreeIndex::is_claimed_smd(const std::string& path) const {
  for (const std::string& folder : self_and_ancestors(folder_of(path)))
    if (qc_folders_.count(folder)) return true;
  const std::string project = project_of(path);
  return !project.empty() && qc_projects_.count(project) > 0;
}

fs::file_time_type TreeIndex::newest_source(const std::string& path) const {
  const std::string ext = lower_extension(path);
  const std::string folder = folder_of(path);
  if (ext == ".qc") return newest_below(project_of(path));
  if (ext == ".gltf" || ext == ".obj") return newest_below(folder);
  fs::file_time_type newest = mtime_.at(path);
  if (ext != ".mdl") return newest;
  // Companions: same folder, "<stem>t.mdl" or "<stem>NN.mdl" ignoring case.
  const std::string stem = to_lower_ascii(fs::path(name_of(path)).stem().string());
  for (const auto& [other, time] : mtime_) {
    if (folder_of(other) != folder) continue;
    const std::string other_stem = to_lower_ascii(fs::path(name_of(other)).stem().string());
    if (lower_extension(other) != ".mdl" || other_stem.size() <= stem.size() ||
        other_stem.compare(0, stem.size(), stem) != 0)
      continue;
    const std::string suffix = other_stem.substr(stem.size());
    if (suffix == "t" || (suffix.size() == 2 && ends_with_two_digits("x" + suffix)))
      newest = std::max(newest, time);
  }
  return newest;
}

} // namespace gb::cli

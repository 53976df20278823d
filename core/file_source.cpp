#include "core/file_source.h"

#include "core/error.h"
#include "core/files.h"
#include "core/strings.h"

namespace gb {

namespace fs = std::filesystem;

std::optional<fs::path> DiskFileSource::find(const fs::path& base,
                                             std::string_view relative) const {
  return find_file_ignore_case(base, relative);
}

std::string DiskFileSource::read(const fs::path& path) const {
  return read_file(path);
}

static std::string memory_key(const fs::path& path) {
  return fs::path(normalize_separators(path.generic_string())).lexically_normal().generic_string();
}

void MemoryFileSource::add(const std::string& path, std::string contents) {
  files_[memory_key(path)] = std::move(contents);
}

std::optional<fs::path> MemoryFileSource::find(const fs::path& base,
                                               std::string_view relative) const {
  std::string rel = normalize_separators(relative);
  fs::path joined = (!rel.empty() && rel.front() == '/') ? fs::path(rel) : base / rel;
  std::string key = memory_key(joined);
  if (files_.count(key)) return fs::path(key);
  for (const auto& [name, contents] : files_) // map order: lexicographically first match wins
    if (equals_ignore_case(name, key)) return fs::path(name);
  return std::nullopt;
}

std::string MemoryFileSource::read(const fs::path& path) const {
  auto it = files_.find(memory_key(path));
  if (it == files_.end()) fail_in_file(path.string(), "no such file");
  return it->second;
}

} // namespace gb

// Where multi-file readers (QC with its SMDs, BMPs and includes; MDL with T.mdl and NN.mdl)
// get their files: the disk, or memory for tests and fuzzing.
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>

namespace gb {

class FileSource {
public:
  virtual ~FileSource() = default;
  // The file `relative` (either separator) names below `base`, matched ignoring ASCII case
  // component by component when the exact name is absent; empty when there is none.
  virtual std::optional<std::filesystem::path> find(const std::filesystem::path& base,
                                                    std::string_view relative) const = 0;
  // Whole contents; throws gb::Error naming the file when it cannot be read.
  virtual std::string read(const std::filesystem::path& path) const = 0;
};

class DiskFileSource final : public FileSource {
public:
  std::optional<std::filesystem::path> find(const std::filesystem::path& base,
                                            std::string_view relative) const override;
  std::string read(const std::filesystem::path& path) const override;
};

// Files held in memory under normalised '/'-separated paths, e.g. "models/x/x.qc".
class MemoryFileSource final : public FileSource {
public:
  void add(const std::string& path, std::string contents);
  std::optional<std::filesystem::path> find(const std::filesystem::path& base,
                                            std::string_view relative) const override;
  std::string read(const std::filesystem::path& path) const override;

private:
  std::map<std::string, std::string> files_;
};

} // namespace gb

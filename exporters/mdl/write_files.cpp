// Writes the serialised files next to each other. Companions (<stem>T.mdl, <stem>NN.mdl) go
// first and the main file last, each atomically, so a reader that sees the main file also
// sees everything it refers to (the order Valve's compiler uses too, §15).
#include "core/error.h"
#include "core/files.h"
#include "exporters/mdl/mdl_compiler.h"

#include <cstdio>

namespace gb {

namespace fs = std::filesystem;

std::vector<fs::path> model_file_paths(const MdlFiles& files, const fs::path& output) {
  if (files.groups.size() > 99)
    fail_in_file(output.string(), "more than 99 sequence group files cannot be named NN.mdl");
  std::vector<fs::path> paths{output};
  const std::string stem = (output.parent_path() / output.stem()).string();
  if (!files.textures.empty()) paths.push_back(stem + "T.mdl");
  for (size_t g = 1; g <= files.groups.size(); ++g) {
    char digits[24];
    std::snprintf(digits, sizeof digits, "%02zu", g);
    paths.push_back(stem + digits + ".mdl");
  }
  return paths;
}

void write_model_files(const MdlFiles& files, const fs::path& output) {
  const std::vector<fs::path> paths = model_file_paths(files, output);
  std::vector<FileToWrite> set;
  size_t next = 1;
  if (!files.textures.empty()) set.push_back({paths[next++], files.textures});
  for (const std::string& group : files.groups) set.push_back({paths[next++], group});
  set.push_back({output, files.main});
  write_files_atomic(set);
}

} // namespace gb

// Writes the serialised files next to each other. Companions (<stem>T.mdl, <stem>NN.mdl) go
// first and the main file last, each atomically, so a reader that sees the main file also
// sees everything it refers to (the order Valve's compiler uses too, §15).
#include "core/error.h"
#include "core/files.h"
#include "exporters/mdl/mdl_compiler.h"

#include <cstdio>
#include <system_error>

namespace gb {

namespace fs = std::filesystem;

namespace {

fs::path companion(const fs::path& output, const std::string& suffix) {
  return output.parent_path() / (output.stem().string() + suffix);
}

std::string group_suffix(size_t group) {
  char digits[32];
  std::snprintf(digits, sizeof digits, "%02zu.mdl", group);
  return digits;
}

} // namespace

void write_model_files(const MdlFiles& files, const fs::path& output) {
  if (files.groups.size() > 99)
    fail_in_file(output.string(), "more than 99 sequence group files cannot be named NN.mdl");
  if (output.has_parent_path()) {
    std::error_code ec;
    fs::create_directories(output.parent_path(), ec);
    if (ec)
      fail_in_file(output.parent_path().string(), "cannot create the folder: " + ec.message());
  }
  if (!files.textures.empty()) write_file_atomic(companion(output, "T.mdl"), files.textures);
  for (size_t g = 0; g < files.groups.size(); ++g)
    write_file_atomic(companion(output, group_suffix(g + 1)), files.groups[g]);
  write_file_atomic(output, files.main);
}

} // namespace gb

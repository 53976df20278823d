// Runs scripts/validate-gltf.mjs (Khronos glTF-Validator) on exported files.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace gb::test {

struct ValidatorRun {
  bool available = false; // node and scripts/node_modules are there
  std::string why_not;    // when not available
  int exit_code = -1;     // 0 = no file has errors
  std::string output;     // the script's per-file lines
};

ValidatorRun run_gltf_validator(const std::vector<std::filesystem::path>& files);

} // namespace gb::test

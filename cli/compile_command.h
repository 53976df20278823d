// `goldbridge compile model.qc [-o out.mdl]`: the studiomdl replacement.
#pragma once

#include "exporters/mdl/mdl_compiler.h"

#include <filesystem>
#include <optional>

namespace gb::cli {

struct CompileRequest {
  std::filesystem::path qc;
  std::optional<std::filesystem::path> output; // default: $modelname's file name, in the cwd
  CompileOptions options;
  bool quiet = false;
};

// Returns the path of the main .mdl written. Throws gb::Error.
std::filesystem::path run_compile(const CompileRequest& request);

} // namespace gb::cli

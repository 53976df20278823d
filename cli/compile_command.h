// `goldbridge compile model.qc [-o out.mdl]`: the studiomdl replacement.
#pragma once

#include "exporters/mdl/mdl_compiler.h"

#include <filesystem>
#include <optional>
#include <vector>

namespace gb::cli {

struct CompileRequest {
  std::filesystem::path qc;
  std::optional<std::filesystem::path> output; // default: $modelname's file name, in the cwd
  CompileOptions options;
  bool quiet = false;
};

// Returns the path of the main .mdl written. Throws gb::Error, also when an output would be
// a file the compile read (the QC, an $include, an SMD, a BMP).
std::filesystem::path run_compile(const CompileRequest& request);

} // namespace gb::cli

// `goldbridge batch IN_DIR OUT_DIR --to mdl|glb|gltf|qc`: convert a whole folder tree,
// mirrored under OUT_DIR, in parallel, incrementally (see README, "batch").
#pragma once

#include "cli/convert_command.h"

#include <filesystem>
#include <string>

namespace gb::cli {

struct BatchRequest {
  std::filesystem::path in_dir;
  std::filesystem::path out_dir;
  std::string to; // "mdl", "glb", "gltf" or "qc"
  // The options of `convert` (scale, rebinding, texture and bone limits...); input and
  // output are set per file.
  ConvertRequest convert;
  unsigned jobs = 0;            // 0 = std::thread::hardware_concurrency()
  bool quiet = false;           // no progress and no summary; failures are still printed
  bool force = false;           // redo up-to-date outputs
  std::filesystem::path report; // empty = no JSON report
  bool previews = false;        // a PNG beside each output and OUT_DIR/index.html
};

// With `previews`, each output gets "<stem>.preview.png" beside it (the first sequence, three-
// quarter view) and OUT_DIR gets index.html (cli/batch_index.h).
// Returns the exit status: 0 when nothing failed, 1 when a file failed (or IN_DIR is not a
// folder), 130 when interrupted by SIGINT/SIGTERM.
int run_batch(const BatchRequest& request);

} // namespace gb::cli

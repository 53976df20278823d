// `goldbridge batch`: which files of a folder tree are inputs, and where each one's output goes.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace gb::cli {

enum class BatchStatus { pending, converted, up_to_date, skipped, failed, interrupted };

// One input of the batch. Paths are '/'-separated and relative to IN_DIR / OUT_DIR, so that
// the report reads the same on every machine and sorts the same whatever -j is.
struct BatchItem {
  std::string input;
  std::string output; // empty when the item is skipped before it gets an output
  std::filesystem::file_time_type newest_source{}; // newest mtime of the input and companions
  BatchStatus status = BatchStatus::pending;
  std::string reason;
  double seconds = 0.0;
  // --previews: what the index page shows of an item that has an output.
  std::string preview; // '/'-separated, relative to OUT_DIR; empty = none
  size_t bones = 0, triangles = 0, sequences = 0, textures = 0;
  std::vector<std::string> warnings; // the conversion's "warning: ..." lines, and a failed preview
};

// A regular file below IN_DIR (cli/batch_walk.h lists them).
struct TreeFile {
  std::string path;
  std::filesystem::file_time_type mtime{};
};

// The batch's items, sorted by input: inputs that need a conversion are `pending` with their
// output set; the rest (same kind as the target, outputs taken by an earlier input) are
// `skipped` with the reason. `target` is "mdl", "glb", "gltf" or "qc".
std::vector<BatchItem> plan_batch(const std::filesystem::path& in_dir,
                                  const std::vector<TreeFile>& files, const std::string& target);

} // namespace gb::cli

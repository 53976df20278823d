// `goldbridge batch`: converting the planned items on a fixed pool of workers.
#pragma once

#include "cli/batch_plan.h"
#include "cli/batch_progress.h"
#include "cli/convert_command.h"

#include <filesystem>

namespace gb::cli {

struct BatchRunOptions {
  std::filesystem::path in_dir;
  std::filesystem::path out_dir;
  ConvertRequest convert; // options for every file; input and output set per file
  bool force = false;     // redo outputs that are up to date
  unsigned jobs = 1;      // workers; each holds one model in memory at a time
  bool previews = false;  // a picture beside each output (cli/batch_preview.h)
};

// Converts every pending item (errors are caught per item and become `failed` with the
// gb::Error message). SIGINT / SIGTERM while running: workers take no new item, finish the
// ones in flight (every write is atomic), and the rest become `interrupted`.
// Returns true when the run was interrupted.
bool run_batch_items(std::vector<BatchItem>& items, const BatchRunOptions& options,
                     BatchProgress& progress);

// One item, in the calling thread (the workers' body; also for tests).
void run_batch_item(BatchItem& item, const BatchRunOptions& options);

} // namespace gb::cli

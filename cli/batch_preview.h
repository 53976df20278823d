// `batch --previews`: a picture of each converted model beside its output, and the counts the
// index page shows, from the .mdl the output is or the input becomes.
#pragma once

#include "cli/batch_plan.h"
#include "cli/batch_run.h"

#include <filesystem>
#include <string>
#include <vector>

namespace gb::cli {

constexpr int kPreviewSize = 256; // pixels per side

// Writes "<output stem>.preview.png" beside `output` and fills the item's preview, counts and
// warnings (the "warning: " lines of `messages`). A preview that cannot be made is one more
// warning, never a failure of the conversion.
void add_preview(BatchItem& item, const BatchRunOptions& options,
                 const std::filesystem::path& output, const std::vector<std::string>& messages);

} // namespace gb::cli

// `batch --previews`: OUT_DIR/index.html, a static page (no server, no network, works from
// file://) with one row per input: status, reason, seconds, counts, warnings and thumbnail.
// Failures come first, then the rest in input order.
#pragma once

#include "cli/batch_plan.h"

#include <filesystem>
#include <string>
#include <vector>

namespace gb::cli {

std::string index_html(const std::vector<BatchItem>& items, const std::filesystem::path& in_dir,
                       double seconds);

} // namespace gb::cli

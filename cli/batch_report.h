// `goldbridge batch`: the end-of-run summary (text) and the --report JSON.
#pragma once

#include "cli/batch_plan.h"

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace gb::cli {

struct BatchTotals {
  size_t converted = 0, up_to_date = 0, skipped = 0, failed = 0, interrupted = 0;
};

BatchTotals count_statuses(const std::vector<BatchItem>& items);

// "N files in S s: converted 12, up to date 3, skipped 2, failed 1[, interrupted 1]".
std::string summary_head(const std::vector<BatchItem>& items, double seconds);

// "converted 12, up to date 3, skipped 2, failed 1" then one line per failure (its reason)
// and per skip; `items` are sorted by input, so the text does not depend on -j.
std::string format_summary(const std::vector<BatchItem>& items, double seconds);

// { "input_dir", "output_dir", "to", "files": [ {input, output, status, reason, seconds} ],
//   "totals": {...}, "seconds" } with files in input order.
nlohmann::json report_json(const std::vector<BatchItem>& items, const std::filesystem::path& in_dir,
                           const std::filesystem::path& out_dir, const std::string& target,
                           double seconds);

} // namespace gb::cli

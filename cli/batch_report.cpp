#include "cli/batch_report.h"

#include "cli/batch_progress.h"

#include <cstdio>

namespace gb::cli {

BatchTotals count_statuses(const std::vector<BatchItem>& items) {
  BatchTotals totals;
  for (const BatchItem& item : items) {
    switch (item.status) {
    case BatchStatus::converted:
      ++totals.converted;
      break;
    case BatchStatus::up_to_date:
      ++totals.up_to_date;
      break;
    case BatchStatus::skipped:
      ++totals.skipped;
      break;
    case BatchStatus::failed:
      ++totals.failed;
      break;
    case BatchStatus::pending:
    case BatchStatus::interrupted:
      ++totals.interrupted;
      break;
    }
  }
  return totals;
}

std::string format_summary(const std::vector<BatchItem>& items, double seconds) {
  const BatchTotals t = count_statuses(items);
  char head[256];
  std::snprintf(head, sizeof head,
                "%zu files in %.2f s: converted %zu, up to date %zu, skipped %zu, failed %zu",
                items.size(), seconds, t.converted, t.up_to_date, t.skipped, t.failed);
  std::string text = head;
  if (t.interrupted) text += ", interrupted " + std::to_string(t.interrupted);
  text += "\n";
  for (const BatchItem& item : items)
    if (item.status == BatchStatus::skipped)
      text += "skipped " + item.input + ": " + item.reason + "\n";
  for (const BatchItem& item : items)
    if (item.status == BatchStatus::failed)
      text += "failed " + item.input + ": " + item.reason + "\n";
  return text;
}

nlohmann::json report_json(const std::vector<BatchItem>& items, const std::filesystem::path& in_dir,
                           const std::filesystem::path& out_dir, const std::string& target,
                           double seconds) {
  nlohmann::json files = nlohmann::json::array();
  for (const BatchItem& item : items) {
    files.push_back({{"input", item.input},
                     {"output", item.output},
                     {"status", status_name(item.status)},
                     {"reason", item.reason},
                     {"seconds", item.seconds}});
  }
  const BatchTotals t = count_statuses(items);
  nlohmann::json totals = {{"files", items.size()},      {"converted", t.converted},
                           {"up_to_date", t.up_to_date}, {"skipped", t.skipped},
                           {"failed", t.failed},         {"interrupted", t.interrupted}};
  return {{"input_dir", in_dir.string()},
          {"output_dir", out_dir.string()},
          {"to", target},
          {"files", files},
          {"totals", totals},
          {"seconds", seconds}};
}

} // namespace gb::cli

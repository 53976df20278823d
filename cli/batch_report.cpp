#include "cli/batch_report.h"

#include "cli/batch_progress.h"
#include "core/strings.h"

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

std::string summary_head(const std::vector<BatchItem>& items, double seconds) {
  const BatchTotals t = count_statuses(items);
  char head[256];
  std::snprintf(head, sizeof head,
                "%zu files in %.2f s: converted %zu, up to date %zu, skipped %zu, failed %zu",
                items.size(), seconds, t.converted, t.up_to_date, t.skipped, t.failed);
  std::string text = head;
  if (t.interrupted) text += ", interrupted " + std::to_string(t.interrupted);
  return text;
}

std::string format_summary(const std::vector<BatchItem>& items, double seconds) {
  std::string text = summary_head(items, seconds) + "\n";
  for (const BatchItem& item : items)
    if (item.status == BatchStatus::skipped)
      text += escape_control_characters("skipped " + item.input + ": " + item.reason) + "\n";
  for (const BatchItem& item : items)
    if (item.status == BatchStatus::failed)
      text += escape_control_characters("failed " + item.input + ": " + item.reason) + "\n";
  return text;
}

namespace {

// JSON strings must be UTF-8, file names need not be: a name that is not is written with its
// bad bytes replaced (U+FFFD) under `key`, and exactly, escaped as \xHH, under `key`_bytes.
void put_text(nlohmann::json& object, const std::string& key, const std::string& text) {
  if (is_valid_utf8(text)) {
    object[key] = text;
    return;
  }
  object[key] = replace_invalid_utf8(text);
  object[key + "_bytes"] = escape_bytes(text);
}

} // namespace

nlohmann::json report_json(const std::vector<BatchItem>& items, const std::filesystem::path& in_dir,
                           const std::filesystem::path& out_dir, const std::string& target,
                           double seconds) {
  nlohmann::json files = nlohmann::json::array();
  for (const BatchItem& item : items) {
    nlohmann::json file = nlohmann::json::object();
    put_text(file, "input", item.input);
    put_text(file, "output", item.output);
    file["status"] = status_name(item.status);
    put_text(file, "reason", item.reason);
    file["seconds"] = item.seconds;
    files.push_back(std::move(file));
  }
  const BatchTotals t = count_statuses(items);
  nlohmann::json totals = {{"files", items.size()},      {"converted", t.converted},
                           {"up_to_date", t.up_to_date}, {"skipped", t.skipped},
                           {"failed", t.failed},         {"interrupted", t.interrupted}};
  nlohmann::json report = nlohmann::json::object();
  put_text(report, "input_dir", in_dir.string());
  put_text(report, "output_dir", out_dir.string());
  report["to"] = target;
  report["files"] = std::move(files);
  report["totals"] = std::move(totals);
  report["seconds"] = seconds;
  return report;
}

} // namespace gb::cli

#include "cli/batch_command.h"

#include "cli/batch_index.h"
#include "cli/batch_plan.h"
#include "cli/batch_progress.h"
#include "cli/batch_report.h"
#include "cli/batch_run.h"
#include "cli/batch_walk.h"
#include "core/error.h"
#include "core/files.h"
#include "core/strings.h"

#include <chrono>
#include <cstdio>
#include <thread>

namespace gb::cli {

namespace fs = std::filesystem;

namespace {

unsigned worker_count(unsigned requested) {
  if (requested > 0) return requested;
  return std::max(1u, std::thread::hardware_concurrency());
}

// Lists go to stdout; failures always to stderr, so --quiet still says what went wrong.
void print_summary(const std::vector<BatchItem>& items, double seconds, bool quiet) {
  if (!quiet) {
    std::fputs(format_summary(items, seconds).c_str(), stdout);
    std::fflush(stdout);
    return;
  }
  for (const BatchItem& item : items)
    if (item.status == BatchStatus::failed)
      std::fprintf(stderr, "%s\n",
                   escape_control_characters("failed " + item.input + ": " + item.reason).c_str());
}

} // namespace

int run_batch(const BatchRequest& request) {
  const auto start = std::chrono::steady_clock::now();
  if (!fs::is_directory(request.in_dir))
    fail_in_file(request.in_dir.string(), "not a folder (batch reads a folder tree)");
  if (const std::string problem = folder_relation_problem(request.in_dir, request.out_dir);
      !problem.empty())
    fail_in_file(request.in_dir.string(), problem);
  if (request.to == "mdl" || request.to == "qc") { // once, not once per file
    ConvertRequest options = request.convert;
    options.input = request.in_dir;
    check_target_options(options);
  }
  const TreeListing listing = list_tree(request.in_dir, request.out_dir);
  std::vector<std::string> notes = remove_stale_temporaries(request.out_dir);
  notes.insert(notes.begin(), listing.notes.begin(), listing.notes.end());
  if (!request.quiet)
    for (const std::string& note : notes) std::fprintf(stderr, "batch: %s\n", note.c_str());
  std::vector<BatchItem> items = plan_batch(request.in_dir, listing.files, request.to);

  size_t pending = 0;
  for (const BatchItem& item : items) pending += item.status == BatchStatus::pending;
  BatchProgress progress(progress_style_for_stderr(request.quiet), pending);
  BatchRunOptions options{
      request.in_dir,  request.out_dir, request.convert, request.force, worker_count(request.jobs),
      request.previews};
  const bool interrupted = run_batch_items(items, options, progress);
  progress.close();

  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  print_summary(items, seconds, request.quiet);
  if (!request.report.empty()) {
    nlohmann::json doc = report_json(items, request.in_dir, request.out_dir, request.to, seconds);
    if (request.report.has_parent_path()) fs::create_directories(request.report.parent_path());
    write_file_atomic(request.report, doc.dump(2) + "\n");
  }
  if (request.previews) {
    fs::create_directories(request.out_dir);
    write_file_atomic(request.out_dir / "index.html", index_html(items, request.in_dir, seconds));
  }
  if (interrupted) return 130;
  return count_statuses(items).failed > 0 ? 1 : 0;
}

} // namespace gb::cli

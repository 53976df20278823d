#include "cli/batch_run.h"

#include "cli/batch_preview.h"
#include "cli/batch_walk.h"
#include "cli/convert_command.h"
#include "core/error.h"
#include "core/temp_files.h"

#include <atomic>
#include <chrono>
#include <csignal>
#include <exception>
#include <system_error>
#include <thread>

namespace gb::cli {

namespace fs = std::filesystem;

namespace {

volatile std::sig_atomic_t g_stop = 0;

// The first signal stops the batch after the files in flight; a second one ends it at once,
// removing the temporary files of those files (core/temp_files.h).
extern "C" void request_stop(int signal_number) {
  if (!g_stop) {
    g_stop = 1;
    return;
  }
  undo_writes_in_flight();
  std::signal(signal_number, SIG_DFL);
  std::raise(signal_number);
}

// Installs the handlers for the run and puts the previous ones back afterwards, so that a
// second Ctrl-C during the last in-flight files does not kill the process mid-rename.
class StopOnSignal {
public:
  StopOnSignal() {
    g_stop = 0;
    struct sigaction action {};
    action.sa_handler = request_stop;
    sigemptyset(&action.sa_mask);
    sigaction(SIGINT, &action, &old_int_);
    sigaction(SIGTERM, &action, &old_term_);
    sigaction(SIGHUP, &action, &old_hup_);
  }
  ~StopOnSignal() {
    sigaction(SIGINT, &old_int_, nullptr);
    sigaction(SIGTERM, &old_term_, nullptr);
    sigaction(SIGHUP, &old_hup_, nullptr);
  }
  StopOnSignal(const StopOnSignal&) = delete;
  StopOnSignal& operator=(const StopOnSignal&) = delete;

private:
  struct sigaction old_int_ {};
  struct sigaction old_term_ {};
  struct sigaction old_hup_ {};
};

// As make does: the output is up to date when it is not older than its newest source. A link
// is never trusted: its target is someone else's file, which the conversion replaces.
bool up_to_date(const fs::path& output, fs::file_time_type newest_source) {
  std::error_code ec;
  if (fs::is_symlink(fs::symlink_status(output, ec))) return false;
  const fs::file_time_type time = fs::last_write_time(output, ec);
  return !ec && time >= newest_source;
}

// load_scene's words for a kind it has no importer for (yet): a skip, not a failure.
bool is_missing_importer(const gb::Error& error) {
  return error.detail().rfind("unsupported input type", 0) == 0;
}

void convert_item(BatchItem& item, const BatchRunOptions& options) {
  // Never write outside OUT_DIR, whatever names the tree holds.
  const fs::path relative = fs::path(item.output).lexically_normal();
  if (relative.is_absolute() || relative.empty() || *relative.begin() == "..")
    fail_in_file(item.input, "output path " + item.output + " leaves the output folder");
  const fs::path output = options.out_dir / relative;
  if (const std::string problem = link_on_output_path(options.out_dir, relative); !problem.empty())
    fail_in_file(item.input, problem);
  if (!options.force && up_to_date(output, item.newest_source)) {
    item.status = BatchStatus::up_to_date;
    if (options.previews) add_preview(item, options, output, {});
    return;
  }
  fs::create_directories(output.parent_path());
  ConvertRequest request = options.convert;
  request.input = options.in_dir / item.input;
  request.output = output;
  request.to.clear(); // the output path already has the kind's extension
  // What a conversion changed (rebinding errors, resized textures) is per file detail; the
  // workers must not interleave it with the progress lines.
  std::vector<std::string> messages;
  request.messages = &messages;
  run_convert(request);
  item.status = BatchStatus::converted;
  if (options.previews) add_preview(item, options, output, messages);
}

} // namespace

void run_batch_item(BatchItem& item, const BatchRunOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  try {
    convert_item(item, options);
  } catch (const gb::Error& e) {
    item.status = is_missing_importer(e) ? BatchStatus::skipped : BatchStatus::failed;
    item.reason = is_missing_importer(e) ? "no importer for this kind yet: " + e.detail()
                                         : std::string(e.what());
  } catch (const std::exception& e) {
    item.status = BatchStatus::failed;
    item.reason = item.input + ": " + e.what();
  } catch (...) {
    item.status = BatchStatus::failed;
    item.reason = item.input + ": unknown error";
  }
  if (item.status == BatchStatus::skipped) item.output.clear();
  item.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

bool run_batch_items(std::vector<BatchItem>& items, const BatchRunOptions& options,
                     BatchProgress& progress) {
  StopOnSignal stop_on_signal;
  std::vector<size_t> pending;
  for (size_t i = 0; i < items.size(); ++i)
    if (items[i].status == BatchStatus::pending) pending.push_back(i);
  // Workers pull the next index: memory is bounded by the `jobs` models in flight, and no
  // worker idles while another has a queue (models differ in size by 1000x).
  std::atomic<size_t> next{0};
  auto work = [&] {
    for (size_t k = next++; k < pending.size() && !g_stop; k = next++) {
      BatchItem& item = items[pending[k]];
      progress.started(item.input);
      run_batch_item(item, options);
      progress.finished(item);
    }
  };
  const unsigned workers = std::max(1u, std::min<unsigned>(options.jobs, unsigned(pending.size())));
  std::vector<std::thread> threads;
  for (unsigned w = 1; w < workers; ++w) threads.emplace_back(work);
  work();
  for (std::thread& thread : threads) thread.join();
  for (BatchItem& item : items)
    if (item.status == BatchStatus::pending) {
      item.status = BatchStatus::interrupted;
      item.output.clear();
    }
  return g_stop != 0;
}

} // namespace gb::cli

#include "cli/batch_progress.h"

#include "core/strings.h"

#include <cstdio>
#include <unistd.h>

namespace gb::cli {

const char* status_name(BatchStatus status) {
  switch (status) {
  case BatchStatus::pending:
    return "pending";
  case BatchStatus::converted:
    return "converted";
  case BatchStatus::up_to_date:
    return "up to date";
  case BatchStatus::skipped:
    return "skipped";
  case BatchStatus::failed:
    return "failed";
  case BatchStatus::interrupted:
    return "interrupted";
  }
  return "unknown";
}

ProgressStyle progress_style_for_stderr(bool quiet) {
  if (quiet) return ProgressStyle::none;
  return ::isatty(STDERR_FILENO) ? ProgressStyle::bar : ProgressStyle::lines;
}

BatchProgress::BatchProgress(ProgressStyle style, size_t total)
    : style_(style), total_(total), start_(std::chrono::steady_clock::now()) {}

void BatchProgress::started(const std::string& input) {
  if (style_ != ProgressStyle::bar) return;
  std::lock_guard<std::mutex> lock(mutex_);
  current_ = input;
  draw_bar();
}

void BatchProgress::finished(const BatchItem& item) {
  if (style_ == ProgressStyle::none) return;
  std::lock_guard<std::mutex> lock(mutex_);
  ++done_;
  if (style_ == ProgressStyle::bar) {
    draw_bar();
    return;
  }
  // What was written when it worked, else the input the reason is about.
  const bool ok = item.status == BatchStatus::converted || item.status == BatchStatus::up_to_date;
  const char* word = item.status == BatchStatus::converted ? "ok" : status_name(item.status);
  std::fprintf(stderr, "[%zu/%zu] %s %s (%.2f s)\n", done_, total_, word,
               escape_control_characters(ok ? item.output : item.input).c_str(), item.seconds);
}

void BatchProgress::close() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (style_ == ProgressStyle::bar) std::fputs("\r\033[K", stderr);
}

// [#####.....] 12/50 3.1 files/s ETA 12 s  a/b/x.qc   (one line, cleared to its end)
void BatchProgress::draw_bar() {
  const int width = 24;
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double rate = seconds > 0.0 ? double(done_) / seconds : 0.0;
  const int filled = total_ ? int(double(width) * double(done_) / double(total_)) : width;
  std::string bar(size_t(filled), '#');
  bar.append(size_t(width - filled), '.');
  std::string eta = rate > 0.0 ? std::to_string(int(double(total_ - done_) / rate + 0.5)) + " s"
                               : std::string("?");
  const std::string shown = escape_control_characters(current_);
  std::string name = shown.size() > 40 ? "..." + shown.substr(shown.size() - 37) : shown;
  std::fprintf(stderr, "\r\033[K[%s] %zu/%zu %.1f files/s ETA %s  %s", bar.c_str(), done_, total_,
               rate, eta.c_str(), name.c_str());
  std::fflush(stderr);
}

} // namespace gb::cli

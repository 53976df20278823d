// `goldbridge batch` progress on stderr: a bar redrawn with '\r' on a terminal, one line per
// finished file otherwise (logs, CI), nothing with --quiet. Safe to call from every worker.
#pragma once

#include "cli/batch_plan.h"

#include <chrono>
#include <cstddef>
#include <mutex>
#include <string>

namespace gb::cli {

enum class ProgressStyle { none, lines, bar };

// `bar` when stderr is a terminal, else `lines`; `none` when quiet.
ProgressStyle progress_style_for_stderr(bool quiet);

class BatchProgress {
public:
  BatchProgress(ProgressStyle style, size_t total);
  void started(const std::string& input);
  void finished(const BatchItem& item);
  void close(); // ends the bar's line

private:
  void draw_bar();

  ProgressStyle style_;
  size_t total_;
  size_t done_ = 0;
  std::string current_;
  std::chrono::steady_clock::time_point start_;
  std::mutex mutex_;
};

// "converted", "up to date", ... as the summary and the report spell them.
const char* status_name(BatchStatus status);

} // namespace gb::cli

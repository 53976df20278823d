// SMD parse throughput: `smd_parse_bench [file.smd ...]`. Without arguments it takes the five
// largest .smd files under $GOLDBRIDGE_CORPUS or ../shared/corpus (beside the project).
// Each file is read into memory once, then parsed repeatedly; prints the best and median MB/s
// (1 MB = 10^6 bytes) per file and over all files, by wall time and by this thread's CPU time
// (the fairer figure on a shared machine), and the lossless write speed for scale.
#include "exporters/smd/smd_writer.h"
#include "importers/smd/smd_reader.h"

#include "core/error.h"
#include "core/files.h"
#include "core/strings.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <vector>

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

fs::path corpus_dir() {
  if (const char* env = std::getenv("GOLDBRIDGE_CORPUS"); env && *env) return env;
  return (fs::path(GOLDBRIDGE_SOURCE_DIR) / ".." / "shared" / "corpus").lexically_normal();
}

std::vector<fs::path> largest_smds(const fs::path& corpus, size_t count) {
  std::vector<std::pair<uintmax_t, fs::path>> files;
  for (const auto& entry : fs::recursive_directory_iterator(corpus))
    if (entry.is_regular_file() && gb::to_lower_ascii(entry.path().extension().string()) == ".smd")
      files.emplace_back(entry.file_size(), entry.path());
  std::sort(files.begin(), files.end(),
            [](const auto& a, const auto& b) { return a.first > b.first; });
  std::vector<fs::path> paths;
  for (size_t i = 0; i < files.size() && i < count; ++i) paths.push_back(files[i].second);
  return paths;
}

// CPU time of this thread: on a shared machine wall time also counts other processes' turns.
double cpu_seconds() {
  timespec now{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return double(now.tv_sec) + double(now.tv_nsec) * 1e-9;
}

struct Runs {
  std::vector<double> wall; // seconds per run, sorted
  std::vector<double> cpu;
};

// At least `min_runs` runs and at least `min_seconds` of wall time in total.
template <typename Work> Runs time_runs(Work work, int min_runs, double min_seconds) {
  Runs runs;
  double total = 0.0;
  while (int(runs.wall.size()) < min_runs || total < min_seconds) {
    const Clock::time_point start = Clock::now();
    const double cpu_start = cpu_seconds();
    work();
    runs.cpu.push_back(cpu_seconds() - cpu_start);
    runs.wall.push_back(std::chrono::duration<double>(Clock::now() - start).count());
    total += runs.wall.back();
  }
  std::sort(runs.wall.begin(), runs.wall.end());
  std::sort(runs.cpu.begin(), runs.cpu.end());
  return runs;
}

double median(const std::vector<double>& sorted) {
  return sorted[sorted.size() / 2];
}

double mb_per_s(size_t bytes, double seconds) {
  return double(bytes) / 1e6 / seconds;
}

} // namespace

int main(int argc, char** argv) {
  std::vector<fs::path> paths(argv + 1, argv + argc);
  if (paths.empty()) paths = largest_smds(corpus_dir(), 5);
  if (paths.empty()) {
    std::fprintf(stderr, "no .smd files given and none found under %s\n", corpus_dir().c_str());
    return 1;
  }
  size_t all_bytes = 0;
  double all_best = 0.0, all_median = 0.0, all_cpu = 0.0;
  try {
    for (const fs::path& path : paths) {
      const std::string text = gb::read_file(path);
      size_t sink = 0; // keeps the parse from being optimised away
      const Runs parse =
          time_runs([&] { sink += gb::parse_smd(text, path.string()).bones.size(); }, 10, 1.0);
      const gb::Scene scene = gb::parse_smd(text, path.string());
      const gb::SmdWriteOptions lossless{.lossless = true, .weight_links = true};
      const Runs write = time_runs(
          [&] {
            sink += scene.meshes.empty() ? gb::write_smd_animation(scene, 0, lossless).size()
                                         : gb::write_smd_reference(scene, 0, lossless).size();
          },
          5, 0.5);
      const size_t bytes = text.size();
      std::printf("%-24s %8zu B  parse: wall best %6.1f median %6.1f, cpu median %6.1f MB/s "
                  "(%zu runs)  write: cpu median %6.1f MB/s  [%zu]\n",
                  path.filename().string().c_str(), bytes, mb_per_s(bytes, parse.wall.front()),
                  mb_per_s(bytes, median(parse.wall)), mb_per_s(bytes, median(parse.cpu)),
                  parse.wall.size(), mb_per_s(bytes, median(write.cpu)), sink % 10);
      all_bytes += bytes;
      all_best += parse.wall.front();
      all_median += median(parse.wall);
      all_cpu += median(parse.cpu);
    }
  } catch (const gb::Error& error) {
    std::fprintf(stderr, "%s\n", error.what());
    return 1;
  }
  std::printf("all %zu files, %zu bytes: parse wall best %.1f MB/s, wall median %.1f MB/s, "
              "cpu median %.1f MB/s\n",
              paths.size(), all_bytes, mb_per_s(all_bytes, all_best),
              mb_per_s(all_bytes, all_median), mb_per_s(all_bytes, all_cpu));
  return 0;
}

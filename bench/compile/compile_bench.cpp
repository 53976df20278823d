// Compile time and peak memory of `goldbridge compile` on one QC (default: the largest corpus
// model source). Prints the median wall time of the load (QC + SMD + BMP) and compile +
// serialise steps over several runs, and the process's peak resident memory.
//
//   compile_bench [model.qc] [runs]

#include "exporters/mdl/mdl_compiler.h"
#include "importers/qc/qc_reader.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sys/resource.h>
#include <vector>

namespace fs = std::filesystem;

static double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

static double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  return values[values.size() / 2];
}

int main(int argc, char** argv) {
  const char* corpus = std::getenv("GOLDBRIDGE_CORPUS");
  fs::path qc = argc > 1 ? fs::path(argv[1])
                         : fs::path(corpus ? corpus : "../shared/corpus") /
                               "hl-sources/player_gordon/models/player/player_gordon.qc";
  const int runs = argc > 2 ? std::max(1, std::atoi(argv[2])) : 7;
  std::vector<double> load_times, compile_times, total_times;
  size_t bytes = 0;
  try {
    for (int run = 0; run < runs; ++run) {
      auto start = std::chrono::steady_clock::now();
      gb::Scene scene = gb::read_qc(qc);
      double load = seconds_since(start);
      auto compile_start = std::chrono::steady_clock::now();
      gb::MdlFiles files = gb::serialize_model(gb::compile_model(scene, {}));
      compile_times.push_back(seconds_since(compile_start));
      load_times.push_back(load);
      total_times.push_back(seconds_since(start));
      bytes = files.main.size();
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "compile_bench: %s\n", e.what());
    return 1;
  }
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  std::printf("%s: %d runs, median load %.4f s, compile+serialise %.4f s, total %.4f s; "
              "main file %zu bytes; peak RSS %.1f MiB\n",
              qc.string().c_str(), runs, median(load_times), median(compile_times),
              median(total_times), bytes, double(usage.ru_maxrss) / 1024.0);
  return 0;
}

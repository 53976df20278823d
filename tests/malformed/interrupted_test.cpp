// Interrupted conversions (issue #12): TERM, HUP or INT during `convert` left `X.tmp-PID`
// files of megabytes behind. The conversion is frozen (SIGSTOP) while its temporary file
// exists, sent the signal, resumed: it must end by that signal with no temporary file left.
#include "tests/malformed/malformed_support.h"
#include "tests/support/test_support.h"

#include <gtest/gtest.h>

#include <fstream>

namespace {

namespace fs = std::filesystem;
using namespace gb::test;

// An SMD of `triangles` triangles (one bone): its .glb takes long enough to write that the
// temporary file can be caught in flight.
void write_big_smd(const fs::path& path, int triangles) {
  fs::create_directories(path.parent_path());
  std::ofstream out(path);
  out << "version 1\nnodes\n0 \"root\" -1\nend\nskeleton\ntime 0\n0 0 0 0 0 0 0\nend\ntriangles\n";
  for (int t = 0; t < triangles; ++t) {
    out << "skin.bmp\n";
    for (int v = 0; v < 3; ++v)
      out << "0 " << t % 1000 + v << " " << t / 1000 << " " << v * t % 7 << " 0 0 1 " << v * 0.5
          << " " << (t % 2) << "\n";
  }
  out << "end\n";
}

// The shell lines that start `command` in the background (job control on, so that SIGINT is
// not ignored), freeze it as soon as a temporary file appears in `out`, send `signal`, and
// print "caught" when the file existed while frozen, "status N" and "left N".
std::string freeze_and_signal(const std::string& command, const fs::path& out,
                              const std::string& signal) {
  const std::string glob = quoted(out.string()) + "/*.tmp-*";
  return "set -m; shopt -s nullglob; " + command + " >/dev/null 2>&1 & pid=$!; " +
         "while kill -0 $pid 2>/dev/null; do f=(" + glob + "); " +
         "if [ ${#f[@]} -gt 0 ]; then kill -STOP $pid; break; fi; done; " + "f=(" + glob + "); " +
         "[ ${#f[@]} -gt 0 ] && echo caught; kill -" + signal + " $pid; kill -CONT $pid; " +
         // wait also returns when the job stops: until it is gone.
         "wait $pid; status=$?; while kill -0 $pid 2>/dev/null; do wait $pid; status=$?; done; " +
         "echo \"status $status\"; f=(" + glob + "); echo \"left ${#f[@]}\"";
}

TEST(Interrupted, SignalDuringConvertLeavesNoTemporaryFile) {
  const CaseDirs dirs = case_dirs("interrupted/convert");
  const fs::path smd = dirs.in / "big.smd";
  write_big_smd(smd, 60000);
  const std::string command = quoted(cli_path().string()) + " convert " + quoted(smd.string()) +
                              " " + quoted((dirs.out / "big.glb").string());
  for (const auto& [signal, status] :
       {std::pair{"TERM", 143}, std::pair{"HUP", 129}, std::pair{"INT", 130}}) {
    SCOPED_TRACE(signal);
    bool caught = false;
    for (int attempt = 0; attempt < 5 && !caught; ++attempt) {
      fs::remove_all(dirs.out);
      fs::create_directories(dirs.out);
      const RunResult run =
          run_shell("bash -c " + quoted(freeze_and_signal(command, dirs.out, signal)));
      caught = run.output.find("caught") != std::string::npos;
      if (!caught) continue;
      EXPECT_NE(run.output.find("status " + std::to_string(status)), std::string::npos)
          << run.output;
      EXPECT_NE(run.output.find("left 0"), std::string::npos) << run.output;
    }
    if (!caught) ADD_FAILURE() << "the temporary file was never caught in flight";
  }
}

} // namespace

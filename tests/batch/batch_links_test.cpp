// `batch` and links (issue #12): a link to an ancestor folder (`ln -s . loop`) was walked 40
// levels deep, converting every model 41 times, and two of them never finished; a link inside
// OUT_DIR was trusted ("up to date" kept a newer foreign file) or written through; OUT_DIR
// equal to IN_DIR said "0 files" with status 0. And interrupted runs: stale `X.tmp-PID` files
// of runs that died are removed, a HUP no longer leaves the files in flight behind.
#include "tests/batch/batch_test_support.h"

#include <gtest/gtest.h>

#include <fstream>

namespace fs = std::filesystem;
using namespace gb::test::batch;

namespace {

const fs::path kCrate = gb::test::source_dir() / "fixtures/crate";
const fs::path kCharacter = gb::test::source_dir() / "fixtures/blender/character.glb";

// in/crate/ (a QC project) and in/hero.glb.
void make_small_input(const fs::path& in) {
  fs::create_directories(in / "crate");
  fs::copy(kCrate, in / "crate", fs::copy_options::recursive);
  fs::copy_file(kCharacter, in / "hero.glb");
}

size_t count_files(const fs::path& dir) {
  size_t count = 0;
  for (auto it = fs::recursive_directory_iterator(dir); it != fs::recursive_directory_iterator();
       ++it)
    count += it->is_regular_file();
  return count;
}

RunResult run_limited(const fs::path& in, const fs::path& out, const std::string& options) {
  return gb::test::run_shell("timeout -k 5 120 " + quoted(gb::test::cli_path()) + " batch " +
                             quoted(in) + " " + quoted(out) + " " + options);
}

} // namespace

TEST(BatchLinks, LinksBackIntoTheTreeAreNotWalked) {
  const fs::path dir = gb::test::scratch_dir("batch_links_loop");
  make_small_input(dir / "in");
  fs::create_directory_symlink(".", dir / "in/loop");
  fs::create_directory_symlink("..", dir / "in/crate/up");
  const RunResult run =
      run_limited(dir / "in", dir / "out", "--to mdl -j2 --report " + quoted(dir / "r.json"));
  ASSERT_NE(run.exit_code, 124) << "never finished";
  EXPECT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("skipped folder link loop"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("skipped folder link crate/up"), std::string::npos) << run.output;
  const nlohmann::json report = read_json(dir / "r.json");
  EXPECT_EQ(report["totals"]["files"], 2) << report.dump(1);
  EXPECT_EQ(count_files(dir / "out"), 2u);
}

TEST(BatchLinks, LinksInsideTheOutputFolderAreNeverTrusted) {
  const fs::path dir = gb::test::scratch_dir("batch_links_out");
  make_small_input(dir / "in");
  // A newer foreign file behind a link where hero.mdl goes, and a folder link where the
  // crate's model goes.
  fs::create_directories(dir / "foreign/crate");
  std::ofstream(dir / "foreign/hero.mdl") << "not ours";
  fs::create_directories(dir / "out");
  fs::create_symlink(dir / "foreign/hero.mdl", dir / "out/hero.mdl");
  fs::create_directory_symlink(dir / "foreign/crate", dir / "out/crate");
  const RunResult run = run_limited(dir / "in", dir / "out", "--to mdl -j1");
  EXPECT_EQ(run.exit_code, 1) << run.output; // the crate cannot be written
  EXPECT_NE(run.output.find("is a link; batch never writes through a link inside OUT_DIR"),
            std::string::npos)
      << run.output;
  EXPECT_FALSE(fs::is_symlink(dir / "out/hero.mdl"));
  EXPECT_TRUE(fs::is_regular_file(dir / "out/hero.mdl"));
  std::ifstream foreign(dir / "foreign/hero.mdl");
  std::string text((std::istreambuf_iterator<char>(foreign)), {});
  EXPECT_EQ(text, "not ours");
  EXPECT_TRUE(fs::is_empty(dir / "foreign/crate")) << "written through the folder link";
}

TEST(BatchLinks, OutputFolderEqualToOrAboveTheInputIsRefused) {
  const fs::path dir = gb::test::scratch_dir("batch_links_same");
  make_small_input(dir / "in");
  const RunResult same = run_limited(dir / "in", dir / "in", "--to mdl");
  EXPECT_EQ(same.exit_code, 1) << same.output;
  EXPECT_NE(same.output.find("OUT_DIR is IN_DIR"), std::string::npos) << same.output;
  const RunResult above = run_limited(dir / "in/crate", dir / "in", "--to mdl");
  EXPECT_EQ(above.exit_code, 1) << above.output;
  EXPECT_NE(above.output.find("IN_DIR lies inside OUT_DIR"), std::string::npos) << above.output;
  EXPECT_FALSE(fs::exists(dir / "in/hero.mdl"));
  EXPECT_FALSE(fs::exists(dir / "in/crate.mdl"));
}

TEST(BatchLinks, StaleTemporaryFilesOfDeadRunsAreRemoved) {
  const fs::path dir = gb::test::scratch_dir("batch_links_stale");
  make_small_input(dir / "in");
  // A pid that is gone (a finished shell), and one that runs but is no goldbridge (a reused pid).
  const RunResult dead = gb::test::run_shell("sh -c 'echo $$'");
  const std::string dead_pid = dead.output.substr(0, dead.output.find('\n'));
  fs::create_directories(dir / "out/crate");
  std::ofstream(dir / ("out/hero.mdl.tmp-" + dead_pid)) << "half a model";
  std::ofstream(dir / "out/crate/x.mdl.tmp-1") << "pid 1 is init, not goldbridge";
  std::ofstream(dir / "out/keep.txt.tmp-notapid") << "not our naming";
  const RunResult run = run_limited(dir / "in", dir / "out", "--to mdl");
  EXPECT_EQ(run.exit_code, 0) << run.output;
  EXPECT_FALSE(fs::exists(dir / ("out/hero.mdl.tmp-" + dead_pid)));
  EXPECT_FALSE(fs::exists(dir / "out/crate/x.mdl.tmp-1"));
  EXPECT_TRUE(fs::exists(dir / "out/keep.txt.tmp-notapid"));
  EXPECT_NE(run.output.find("hero.mdl.tmp-" + dead_pid + ": a temporary file of process"),
            std::string::npos)
      << run.output;
}

// A goldbridge that runs: the hidden Assimp check command, reading its model from a FIFO it
// holds open for writing too, so that it waits (until killed, or its own alarm) as a real
// conversion in flight does. Its pid, once it runs as goldbridge.
std::string start_waiting_goldbridge(const fs::path& dir) {
  const fs::path fifo = dir / "wait.fifo";
  EXPECT_EQ(gb::test::run_shell("mkfifo " + quoted(fifo)).exit_code, 0);
  const RunResult started =
      gb::test::run_shell(quoted(gb::test::cli_path()) + " __assimp-check live.obj <> " +
                          quoted(fifo) + " > /dev/null 2>&1 & echo $!");
  const std::string pid = started.output.substr(0, started.output.find('\n'));
  for (int i = 0; i < 200; ++i) { // a few seconds at most: until the exec is done
    std::string comm;
    std::getline(std::ifstream("/proc/" + pid + "/comm") >> std::ws, comm);
    if (comm.rfind("goldbridge", 0) == 0) break;
    gb::test::run_shell("sleep 0.02");
  }
  return pid;
}

TEST(BatchLinks, TemporaryFilesOfAGoldbridgeStillRunningAreLeftToIt) {
  const fs::path dir = gb::test::scratch_dir("batch_links_live");
  make_small_input(dir / "in");
  const std::string live_pid = start_waiting_goldbridge(dir);
  ASSERT_FALSE(live_pid.empty());
  const RunResult dead = gb::test::run_shell("sh -c 'echo $$'");
  const std::string dead_pid = dead.output.substr(0, dead.output.find('\n'));
  fs::create_directories(dir / "out/crate");
  std::ofstream(dir / ("out/crate/crate.mdl.tmp-" + live_pid)) << "a model being written";
  std::ofstream(dir / ("out/other.mdl.old-" + live_pid)) << "a previous output moved aside";
  std::ofstream(dir / ("out/hero.mdl.tmp-" + dead_pid)) << "half a model";
  const RunResult run = run_limited(dir / "in", dir / "out", "--to mdl");
  gb::test::run_shell("kill -9 " + live_pid);
  EXPECT_EQ(run.exit_code, 0) << run.output;
  EXPECT_TRUE(fs::exists(dir / ("out/crate/crate.mdl.tmp-" + live_pid))) << run.output;
  EXPECT_TRUE(fs::exists(dir / ("out/other.mdl.old-" + live_pid))) << run.output;
  EXPECT_FALSE(fs::exists(dir / "out/other.mdl")) << "put back while its writer still runs";
  EXPECT_FALSE(fs::exists(dir / ("out/hero.mdl.tmp-" + dead_pid))) << run.output;
  EXPECT_EQ(run.output.find("process " + live_pid + ","), std::string::npos) << run.output;
}

TEST(BatchLinks, HangupFinishesTheFilesInFlightAndLeavesNoTemporaryFile) {
  GB_REQUIRE_CORPUS(corpus);
  const fs::path dir = gb::test::scratch_dir("batch_links_hup");
  make_replicated_input(dir / "in", corpus, 300);
  // SIGHUP once the first file is done (its progress line is out): by then the handler is set.
  const std::string log = quoted(dir / "hup.log");
  const std::string command = quoted(gb::test::cli_path()) + " batch " + quoted(dir / "in") + " " +
                              quoted(dir / "out") + " --to glb -j2";
  const RunResult run = gb::test::run_shell(
      "{ " + command + " > " + log + " 2>&1 & pid=$!; i=0; while [ ! -s " + log +
      " ] && [ $i -lt 1200 ]; do sleep 0.05; i=$((i + 1)); done; kill -HUP $pid; wait $pid; " +
      "status=$?; cat " + log + "; exit $status; }");
  EXPECT_EQ(run.exit_code, 130) << run.output;
  EXPECT_TRUE(temp_files(dir / "out").empty());
  for (const auto& [path, bytes] : file_bytes(dir / "out"))
    EXPECT_TRUE(is_complete_glb(dir / "out" / path)) << path;
}

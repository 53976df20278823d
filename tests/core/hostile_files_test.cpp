// The core of issue #12's file rules: which files read_file opens, the size limit, the folder
// tree references must stay in, never writing over what was read, and undoing the writes in
// flight when a signal ends the process.
#include "core/error.h"
#include "core/files.h"
#include "core/outside_files.h"
#include "core/temp_files.h"
#include "tests/support/test_support.h"

#include <gtest/gtest.h>

#include <fstream>
#include <functional>
#include <sys/stat.h>

namespace {

namespace fs = std::filesystem;

std::string error_of(const std::function<void()>& action) {
  try {
    action();
  } catch (const gb::Error& e) {
    return e.what();
  }
  return {};
}

TEST(HostileFiles, ReadFileRefusesWhatIsNoRegularFile) {
  const fs::path dir = gb::test::scratch_dir("hostile_files/regular");
  ASSERT_EQ(::mkfifo((dir / "pipe").c_str(), 0644), 0);
  fs::create_directories(dir / "folder");
  fs::create_symlink("/dev/null", dir / "null");
  EXPECT_NE(
      error_of([&] { gb::read_file(dir / "pipe"); }).find("pipe: not a regular file (a FIFO)"),
      std::string::npos);
  EXPECT_NE(error_of([&] { gb::read_file(dir / "folder"); }).find("folder: is a folder"),
            std::string::npos);
  EXPECT_NE(error_of([&] {
              gb::read_file_head(dir / "null", 4);
            }).find("not a regular file (a character device)"),
            std::string::npos);
  EXPECT_EQ(gb::not_a_regular_file(dir / "folder"), "is a folder");
  EXPECT_EQ(gb::not_a_regular_file(dir / "absent"), "");
}

TEST(HostileFiles, SizeLimitAppliesToWholeReadsOnly) {
  const fs::path file = gb::test::scratch_dir("hostile_files/size") / "ten";
  std::ofstream(file) << "0123456789";
  const uint64_t saved = gb::max_input_size();
  gb::set_max_input_size(9);
  EXPECT_NE(error_of([&] { gb::read_file(file); }).find("more than the input size limit of 9"),
            std::string::npos);
  EXPECT_EQ(gb::read_file_head(file, 4), "0123");
  gb::set_max_input_size(10);
  EXPECT_EQ(gb::read_file(file), "0123456789");
  gb::set_max_input_size(saved);
}

TEST(HostileFiles, LiesInsideResolvesDotsAndLinks) {
  const fs::path dir = gb::test::scratch_dir("hostile_files/inside");
  fs::create_directories(dir / "model/sub");
  fs::create_directories(dir / "secret");
  std::ofstream(dir / "secret/x.png") << "x";
  fs::create_symlink(dir / "secret/x.png", dir / "model/link.png");
  EXPECT_TRUE(gb::lies_inside(dir / "model/sub/../a.png", dir / "model"));
  EXPECT_TRUE(gb::lies_inside(dir / "model/sub/b.png", dir / "model"));
  EXPECT_FALSE(gb::lies_inside(dir / "model/../secret/x.png", dir / "model"));
  EXPECT_FALSE(gb::lies_inside(dir / "model/link.png", dir / "model"));
  EXPECT_FALSE(gb::lies_inside(dir / "model2/a.png", dir / "model")); // a prefix is no folder
}

TEST(HostileFiles, WritesNeverReplaceAFileThatWasRead) {
  const fs::path dir = gb::test::scratch_dir("hostile_files/read_log");
  std::ofstream(dir / "in.qc") << "source";
  {
    gb::FilesReadLog log("in.qc");
    gb::read_file(dir / "in.qc");
    EXPECT_NE(error_of([&] {
                gb::write_file_atomic(dir / "." / "in.qc", "model");
              }).find("in.qc: the output"),
              std::string::npos);
    gb::write_file_atomic(dir / "out.mdl", "model");
  }
  EXPECT_EQ(gb::read_file(dir / "in.qc"), "source");
  gb::write_file_atomic(dir / "in.qc", "no log: allowed");
  EXPECT_EQ(gb::read_file(dir / "in.qc"), "no log: allowed");
}

TEST(HostileFiles, UndoRemovesTheTemporaryAndPutsTheOldOutputBack) {
  const fs::path dir = gb::test::scratch_dir("hostile_files/undo");
  std::ofstream(dir / "x.mdl.tmp-7") << "half";
  std::ofstream(dir / "x.mdl.old-7") << "previous";
  {
    const gb::InFlightWrite write(dir / "x.mdl.tmp-7", dir / "x.mdl.old-7", dir / "x.mdl");
    gb::undo_writes_in_flight(); // as the signal handler does
  }
  EXPECT_FALSE(fs::exists(dir / "x.mdl.tmp-7"));
  EXPECT_FALSE(fs::exists(dir / "x.mdl.old-7"));
  EXPECT_EQ(gb::read_file(dir / "x.mdl"), "previous");
  // Finished writes are forgotten: nothing is touched any more.
  std::ofstream(dir / "y.mdl.tmp-7") << "done";
  { const gb::InFlightWrite write(dir / "y.mdl.tmp-7", dir / "y.mdl.old-7", dir / "y.mdl"); }
  gb::undo_writes_in_flight();
  EXPECT_TRUE(fs::exists(dir / "y.mdl.tmp-7"));
}

TEST(HostileFiles, TemporaryNamesCarryTheirPid) {
  EXPECT_EQ(gb::temp_file_pid("x.mdl.tmp-1234"), 1234);
  EXPECT_EQ(gb::temp_file_pid("x.mdl.old-99"), 99);
  EXPECT_EQ(gb::temp_file_pid("x.mdl"), 0);
  EXPECT_EQ(gb::temp_file_pid("x.mdl.tmp-12a"), 0);
  EXPECT_EQ(gb::temp_file_pid(".tmp-5"), 0);
}

} // namespace

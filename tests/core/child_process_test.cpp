// core/child_process.h: the child is another program; its exit code, the signal that ended
// it, a hang past the limit and a start that failed are reported, its standard output comes
// back cut at the limit, and its standard input is what the caller gave.
#include "core/child_process.h"

#include <chrono>
#include <csignal>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace {

using namespace std::chrono_literals;
using gb::ChildOutcome;

ChildOutcome run_shell(const std::string& script, std::string_view input = {},
                       std::chrono::milliseconds limit = 10s) {
  return gb::run_program("/bin/sh", {"-c", script}, input, limit);
}

TEST(ChildProcess, ExitStatusAndOutputComeBack) {
  const ChildOutcome outcome = run_shell("printf 'from the child'; exit 3");
  EXPECT_EQ(outcome.end, ChildOutcome::End::Exited);
  EXPECT_EQ(outcome.code, 3);
  EXPECT_EQ(outcome.message, "from the child");
  EXPECT_EQ(gb::describe_child_end(outcome, 10s), "exit code 3");
}

TEST(ChildProcess, InputIsTheChildsStandardInput) {
  // 3 MB: far more than a pipe or socket buffer holds, while the child is still reading.
  const std::string input(3'000'000, 'q');
  const ChildOutcome outcome = run_shell("wc -c", input);
  EXPECT_EQ(outcome.end, ChildOutcome::End::Exited);
  EXPECT_EQ(outcome.code, 0);
  EXPECT_EQ(std::stoul(outcome.message), 3'000'000u) << outcome.message;
}

TEST(ChildProcess, ChildThatReadsNoInputDoesNotHurtTheCaller) {
  // Its input end closes with megabytes unsent: EPIPE, not a SIGPIPE in this process.
  const ChildOutcome outcome = run_shell("exec 0<&-; exit 4", std::string(3'000'000, 'q'));
  EXPECT_EQ(outcome.end, ChildOutcome::End::Exited);
  EXPECT_EQ(outcome.code, 4);
}

TEST(ChildProcess, AbortIsReportedAsItsSignal) {
  const ChildOutcome outcome = run_shell("kill -ABRT $$");
  EXPECT_EQ(outcome.end, ChildOutcome::End::Signalled);
  EXPECT_EQ(outcome.signal, SIGABRT);
  EXPECT_EQ(gb::describe_child_end(outcome, 10s).rfind("signal 6 (", 0), 0u)
      << gb::describe_child_end(outcome, 10s);
}

TEST(ChildProcess, SegmentationFaultIsReportedAsItsSignal) {
  const ChildOutcome outcome = run_shell("kill -SEGV $$");
  EXPECT_EQ(outcome.end, ChildOutcome::End::Signalled);
  EXPECT_EQ(outcome.signal, SIGSEGV);
}

TEST(ChildProcess, FatalSignalIgnoredHereIsFatalInTheChild) {
  // An ignored signal stays ignored across exec; the runner gives the fatal ones back their
  // default action.
  const auto previous = std::signal(SIGSEGV, SIG_IGN);
  const ChildOutcome outcome = run_shell("kill -SEGV $$");
  std::signal(SIGSEGV, previous);
  EXPECT_EQ(outcome.end, ChildOutcome::End::Signalled);
  EXPECT_EQ(outcome.signal, SIGSEGV);
}

TEST(ChildProcess, LongOutputIsCutAtTheLimit) {
  // 100 000 bytes: more than a pipe holds, so the child blocks unless the output is read
  // while it runs.
  const ChildOutcome outcome = run_shell("head -c 100000 /dev/zero | tr '\\0' x");
  EXPECT_EQ(outcome.end, ChildOutcome::End::Exited);
  EXPECT_EQ(outcome.code, 0);
  EXPECT_EQ(outcome.message, std::string(gb::kChildMessageLimit, 'x'));
}

TEST(ChildProcess, HangIsKilledAtTheLimit) {
  const auto start = std::chrono::steady_clock::now();
  const ChildOutcome outcome = gb::run_program("/bin/sleep", {"60"}, {}, 300ms);
  const auto took = std::chrono::steady_clock::now() - start;
  EXPECT_EQ(outcome.end, ChildOutcome::End::TimedOut);
  EXPECT_LT(took, 20s);
  EXPECT_GE(took, 290ms);
  EXPECT_EQ(gb::describe_child_end(outcome, 120s), "the time limit of 120 s");
}

TEST(ChildProcess, MissingProgramIsNotStarted) {
  const ChildOutcome outcome = gb::run_program("/nonexistent/goldbridge", {}, "input", 10s);
  EXPECT_EQ(outcome.end, ChildOutcome::End::NotStarted);
  EXPECT_EQ(gb::describe_child_end(outcome, 10s).rfind("no start", 0), 0u);
}

TEST(ChildProcess, OwnExecutableStartsThisProgram) {
  const std::string self = gb::own_executable();
  ASSERT_FALSE(self.empty()) << "/proc is not mounted";
  // This test binary, asked for nothing but its test list, runs and says so.
  const ChildOutcome outcome =
      gb::run_program(self, {"--gtest_list_tests", "--gtest_filter=ChildProcess.Own*"}, {}, 60s);
  EXPECT_EQ(outcome.end, ChildOutcome::End::Exited);
  EXPECT_EQ(outcome.code, 0);
  EXPECT_NE(outcome.message.find("OwnExecutableStartsThisProgram"), std::string::npos)
      << outcome.message;
}

} // namespace

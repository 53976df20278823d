// core/child_process.h: a crash, a hang or an exception in the child is reported, never
// shared with the test process, and a normal return comes back as the exit code.
#include "core/child_process.h"

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <stdexcept>
#include <thread>

#include <gtest/gtest.h>

namespace {

using namespace std::chrono_literals;
using gb::ChildOutcome;

TEST(ChildProcess, ReturnValueIsTheExitCode) {
  int touched = 0;
  const ChildOutcome outcome = gb::run_in_child(
      [&](std::string& message) {
        touched = 1; // the child's copy: the parent's stays 0
        message = "from the child";
        return 3;
      },
      10s);
  EXPECT_EQ(outcome.end, ChildOutcome::End::Exited);
  EXPECT_EQ(outcome.code, 3);
  EXPECT_EQ(outcome.message, "from the child");
  EXPECT_EQ(touched, 0);
}

TEST(ChildProcess, AbortIsReportedAsItsSignal) {
  const ChildOutcome outcome = gb::run_in_child([](std::string&) -> int { std::abort(); }, 10s);
  EXPECT_EQ(outcome.end, ChildOutcome::End::Signalled);
  EXPECT_EQ(outcome.signal, SIGABRT);
  EXPECT_EQ(gb::describe_child_end(outcome, 10s).rfind("signal 6 (", 0), 0u)
      << gb::describe_child_end(outcome, 10s);
}

TEST(ChildProcess, SegmentationFaultIsReportedAsItsSignal) {
  const ChildOutcome outcome = gb::run_in_child(
      [](std::string&) -> int {
        std::raise(SIGSEGV);
        return 0;
      },
      10s);
  EXPECT_EQ(outcome.end, ChildOutcome::End::Signalled);
  EXPECT_EQ(outcome.signal, SIGSEGV);
}

TEST(ChildProcess, ExceptionEndsTheChildWith125) {
  const ChildOutcome outcome =
      gb::run_in_child([](std::string&) -> int { throw std::runtime_error("no"); }, 10s);
  EXPECT_EQ(outcome.end, ChildOutcome::End::Exited);
  EXPECT_EQ(outcome.code, 125);
}

TEST(ChildProcess, LongMessageIsCutAtTheLimit) {
  const ChildOutcome outcome = gb::run_in_child(
      [](std::string& message) {
        message.assign(100000, 'x');
        return 0;
      },
      10s);
  EXPECT_EQ(outcome.end, ChildOutcome::End::Exited);
  EXPECT_EQ(outcome.message, std::string(gb::kChildMessageLimit, 'x'));
}

TEST(ChildProcess, HangIsKilledAtTheLimit) {
  const auto start = std::chrono::steady_clock::now();
  const ChildOutcome outcome = gb::run_in_child(
      [](std::string&) {
        std::this_thread::sleep_for(60s);
        return 0;
      },
      300ms);
  const auto took = std::chrono::steady_clock::now() - start;
  EXPECT_EQ(outcome.end, ChildOutcome::End::TimedOut);
  EXPECT_LT(took, 20s);
  EXPECT_GE(took, 290ms);
  EXPECT_EQ(gb::describe_child_end(outcome, 120s), "the time limit of 120 s");
}

} // namespace

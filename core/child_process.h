// Running untrusted library code where its crash cannot take goldbridge down with it.
//
// Some readers we link (Debian's libassimp 5.2.5) abort or fault on damaged input: an
// ai_assert in its binary FBX tokenizer ends the process. run_in_child runs a piece of work in
// a forked copy of the process and reports how it ended, so the caller can refuse the file
// with an error instead of dying, and can stop a hang at a time limit.
#pragma once

#include <chrono>
#include <cstddef>
#include <functional>
#include <string>

namespace gb {

struct ChildOutcome {
  enum class End {
    Exited,     // `code` is what the work returned
    Signalled,  // `signal` ended it (abort, segmentation fault, ...)
    TimedOut,   // killed at the time limit
    NotStarted, // fork failed; nothing ran
  };
  End end = End::NotStarted;
  int code = 0;
  int signal = 0;
  std::string message; // what the work left in its message (Exited only)
};

// The most of a child's message that comes back: one write below PIPE_BUF never blocks.
constexpr size_t kChildMessageLimit = 4000;

// Forks, runs `work` in the child and ends the child with its return value (an exception
// ends it with 125); what `work` puts in its string argument (its first kChildMessageLimit
// bytes) comes back as ChildOutcome::message. In the child the default actions of the fatal signals
// are restored, so a crash there is a crash of the child even under a fuzzer's or sanitizer's
// handlers, and it ends with _exit: no atexit handler, no leak check, no buffered output of the
// parent is run twice. The work must use only what a forked child of a threaded program may: no
// locks other threads could hold. Waits at most `limit`, then kills the child.
ChildOutcome run_in_child(const std::function<int(std::string& message)>& work,
                          std::chrono::milliseconds limit);

// "signal 6 (Aborted)", "the time limit of 120 s", ...: how a child that did not exit ended.
std::string describe_child_end(const ChildOutcome& outcome, std::chrono::milliseconds limit);

} // namespace gb

// Running untrusted library code where its crash cannot take goldbridge down with it.
//
// Some readers we link (Debian's libassimp 5.2.5) abort or fault on damaged input: an
// ai_assert in its binary FBX tokenizer ends the process. run_program starts another program
// (in practice goldbridge itself on a hidden command that does the risky work) and reports how
// it ended, so the caller can refuse the file with an error instead of dying, and can stop a
// hang at a time limit.
//
// The child is a new program image (posix_spawn: fork and exec with nothing in between), never
// a bare fork: a forked copy of a threaded process (batch -j) may only call async-signal-safe
// functions, and work done there could wait forever on a lock (malloc, stdio, a static's
// guard...) that another thread held at the moment of the fork.
#pragma once

#include <chrono>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace gb {

struct ChildOutcome {
  enum class End {
    Exited,     // `code` is the program's exit status
    Signalled,  // `signal` ended it (abort, segmentation fault, ...)
    TimedOut,   // killed at the time limit
    NotStarted, // the program could not be started; nothing ran
  };
  End end = End::NotStarted;
  int code = 0;
  int signal = 0;
  std::string message; // the start of what the program wrote to its standard output
};

// The most of a child's standard output that is kept; the rest is read and dropped.
constexpr size_t kChildMessageLimit = 4000;

// Starts `program` (a path, not searched in PATH) with `args` after its name, `input` as its
// standard input (then end of file), its standard output captured as ChildOutcome::message
// (the first kChildMessageLimit bytes), its standard error and environment this process's.
// Signals the child's fatal signals would otherwise ignore get their default action, so a
// crash there is a crash of the child. Waits at most `limit`, then kills the child. Safe to
// call from several threads at once.
ChildOutcome run_program(const std::string& program, const std::vector<std::string>& args,
                         std::string_view input, std::chrono::milliseconds limit);

// The path that starts this very program again: /proc/self/exe, which stays the running
// binary even when the file is replaced on disk (a rebuild during a batch). Empty when /proc
// is not mounted.
std::string own_executable();

// "signal 6 (Aborted)", "the time limit of 120 s", ...: how a child that did not exit ended.
std::string describe_child_end(const ChildOutcome& outcome, std::chrono::milliseconds limit);

} // namespace gb

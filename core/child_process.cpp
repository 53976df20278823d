#include "core/child_process.h"

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstring>

#include <fcntl.h>
#include <poll.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

namespace gb {
namespace {

void restore_fatal_signals() {
  for (int sig : {SIGABRT, SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGTRAP}) std::signal(sig, SIG_DFL);
}

[[noreturn]] void run_and_exit(const std::function<int(std::string&)>& work, int message_out) {
  restore_fatal_signals();
  int code = 125;
  std::string message;
  try {
    code = work(message);
  } catch (...) {
  }
  if (!message.empty()) {
    const ssize_t written =
        write(message_out, message.data(), std::min(message.size(), kChildMessageLimit));
    (void)written; // a message lost is only a less precise error
  }
  _exit(code);
}

std::string read_message(int message_in) {
  std::string message(kChildMessageLimit, '\0');
  const ssize_t got = read(message_in, message.data(), message.size());
  message.resize(got > 0 ? size_t(got) : 0);
  return message;
}

// Waits for `child` to end, at most until `deadline`; true when it ended in time. A pidfd
// (Linux 5.3) is pollable for the child's end; without one, waitpid is polled every few ms.
bool wait_for_end(pid_t child, std::chrono::steady_clock::time_point deadline) {
  // glibc 2.36 declares pidfd_open without C linkage for C++; the system call is the same.
  const int pidfd = int(syscall(SYS_pidfd_open, child, 0));
  for (;;) {
    const auto left =
        std::chrono::ceil<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) break;
    const int wait_ms = int(std::min<long long>(left.count(), pidfd >= 0 ? 1 << 30 : 5));
    if (pidfd >= 0) {
      pollfd fd{pidfd, POLLIN, 0};
      if (poll(&fd, 1, wait_ms) > 0) break;
    } else {
      siginfo_t info{};
      if (waitid(P_PID, id_t(child), &info, WEXITED | WNOHANG | WNOWAIT) == 0 && info.si_pid) break;
      poll(nullptr, 0, wait_ms);
    }
  }
  if (pidfd >= 0) close(pidfd);
  siginfo_t info{};
  return waitid(P_PID, id_t(child), &info, WEXITED | WNOHANG | WNOWAIT) == 0 && info.si_pid;
}

ChildOutcome reap(pid_t child) {
  int status = 0;
  while (waitpid(child, &status, 0) < 0 && errno == EINTR) {
  }
  ChildOutcome outcome;
  if (WIFSIGNALED(status)) {
    outcome.end = ChildOutcome::End::Signalled;
    outcome.signal = WTERMSIG(status);
  } else {
    outcome.end = ChildOutcome::End::Exited;
    outcome.code = WEXITSTATUS(status);
  }
  return outcome;
}

} // namespace

ChildOutcome run_in_child(const std::function<int(std::string&)>& work,
                          std::chrono::milliseconds limit) {
  // Non-blocking, and read only once the child has ended: another thread's child inheriting
  // the write end cannot make this wait.
  int message[2];
  if (pipe2(message, O_CLOEXEC | O_NONBLOCK) != 0) return {};
  const auto deadline = std::chrono::steady_clock::now() + limit;
  const pid_t child = fork();
  if (child == 0) run_and_exit(work, message[1]);
  close(message[1]);
  ChildOutcome outcome;
  if (child > 0 && !wait_for_end(child, deadline)) {
    kill(child, SIGKILL);
    reap(child);
    outcome.end = ChildOutcome::End::TimedOut;
  } else if (child > 0) {
    outcome = reap(child);
    if (outcome.end == ChildOutcome::End::Exited) outcome.message = read_message(message[0]);
  }
  close(message[0]);
  return outcome;
}

std::string describe_child_end(const ChildOutcome& outcome, std::chrono::milliseconds limit) {
  switch (outcome.end) {
  case ChildOutcome::End::Exited:
    return "exit code " + std::to_string(outcome.code);
  case ChildOutcome::End::Signalled:
    return "signal " + std::to_string(outcome.signal) + " (" + strsignal(outcome.signal) + ")";
  case ChildOutcome::End::TimedOut:
    return "the time limit of " + std::to_string(limit.count() / 1000) + " s";
  case ChildOutcome::End::NotStarted:
    break;
  }
  return "no start (fork failed)";
}

} // namespace gb

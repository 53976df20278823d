#include "core/child_process.h"

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <utility>

#include <fcntl.h>
#include <poll.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace gb {
namespace {

// A file descriptor closed when it goes out of scope.
class Fd {
public:
  Fd() = default;
  explicit Fd(int fd) : fd_(fd) {}
  Fd(Fd&& other) noexcept : fd_(std::exchange(other.fd_, -1)) {}
  Fd& operator=(Fd&& other) noexcept {
    reset();
    fd_ = std::exchange(other.fd_, -1);
    return *this;
  }
  ~Fd() { reset(); }
  int get() const { return fd_; }
  bool is_open() const { return fd_ >= 0; }
  void reset() {
    if (fd_ >= 0) close(fd_);
    fd_ = -1;
  }

private:
  int fd_ = -1;
};

// Both ends are close-on-exec: another thread's child never keeps one open past its exec.
// The child's standard input is a socket so that feeding a child that stopped reading fails
// with EPIPE (MSG_NOSIGNAL) instead of raising SIGPIPE here. Only this process's ends are
// non-blocking.
struct Channels {
  Fd to_child, child_input, from_child, child_output;
};

bool make_channels(Channels& channels) {
  int input[2], output[2];
  if (socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, input) != 0) return false;
  channels.to_child = Fd(input[0]), channels.child_input = Fd(input[1]);
  if (pipe2(output, O_CLOEXEC) != 0) return false;
  channels.from_child = Fd(output[0]), channels.child_output = Fd(output[1]);
  for (int fd : {channels.to_child.get(), channels.from_child.get()})
    if (fcntl(fd, F_SETFL, fcntl(fd, F_GETFL) | O_NONBLOCK) != 0) return false;
  return true;
}

// posix_spawn is fork and exec with only async-signal-safe steps between them (glibc: a
// vfork-like clone). Exec already resets caught signals; the fatal ones this process ignores
// are reset too, and nothing is blocked.
pid_t spawn(const std::string& program, const std::vector<std::string>& args, int input,
            int output) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, input, STDIN_FILENO);
  posix_spawn_file_actions_adddup2(&actions, output, STDOUT_FILENO);
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  sigset_t none, fatal;
  sigemptyset(&none);
  sigemptyset(&fatal);
  for (int sig : {SIGABRT, SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGTRAP}) sigaddset(&fatal, sig);
  posix_spawnattr_setsigmask(&attributes, &none);
  posix_spawnattr_setsigdefault(&attributes, &fatal);
  posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);
  std::vector<char*> argv{const_cast<char*>(program.c_str())};
  for (const std::string& arg : args) argv.push_back(const_cast<char*>(arg.c_str()));
  argv.push_back(nullptr);
  pid_t child = -1;
  const int error =
      posix_spawn(&child, program.c_str(), &actions, &attributes, argv.data(), environ);
  posix_spawnattr_destroy(&attributes);
  posix_spawn_file_actions_destroy(&actions);
  return error == 0 ? child : -1;
}

// Keeps the first kChildMessageLimit bytes of what `output` holds now; false at its end.
bool read_available(int output, std::string& message) {
  char buffer[4096];
  for (;;) {
    const ssize_t got = read(output, buffer, sizeof buffer);
    if (got > 0) {
      message.append(buffer, std::min(size_t(got), kChildMessageLimit - message.size()));
    } else if (got < 0 && errno == EINTR) {
      continue;
    } else {
      return got < 0 && errno == EAGAIN; // more may come
    }
  }
}

// Sends what `input` takes now of `rest`; false once all is sent or the child stopped reading.
bool write_available(int input, std::string_view& rest) {
  while (!rest.empty()) {
    const ssize_t sent = send(input, rest.data(), rest.size(), MSG_NOSIGNAL | MSG_DONTWAIT);
    if (sent > 0)
      rest.remove_prefix(size_t(sent));
    else if (!(sent < 0 && errno == EINTR))
      return sent < 0 && (errno == EAGAIN || errno == EWOULDBLOCK);
  }
  return false;
}

bool has_ended(pid_t child) {
  siginfo_t info{};
  return waitid(P_PID, id_t(child), &info, WEXITED | WNOHANG | WNOWAIT) == 0 && info.si_pid;
}

// Feeds the child its input and collects its output until it ends (true) or `deadline`
// passes (false). The output is read as it comes, so a child writing more than a pipe holds
// never blocks. A pidfd (Linux 5.3) is pollable for the child's end; without one, the loop
// wakes every few ms to look.
bool exchange_until_end(pid_t child, std::string_view input, Channels& channels,
                        std::string& message, std::chrono::steady_clock::time_point deadline) {
  // glibc 2.36 declares pidfd_open without C linkage for C++; the system call is the same.
  const Fd pidfd(int(syscall(SYS_pidfd_open, child, 0)));
  if (input.empty()) channels.to_child.reset(); // end of file at once
  for (;;) {
    if (has_ended(child)) return true;
    const auto left =
        std::chrono::ceil<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) return false;
    pollfd watched[3];
    nfds_t count = 0;
    if (pidfd.is_open()) watched[count++] = {pidfd.get(), POLLIN, 0};
    if (channels.from_child.is_open()) watched[count++] = {channels.from_child.get(), POLLIN, 0};
    if (channels.to_child.is_open()) watched[count++] = {channels.to_child.get(), POLLOUT, 0};
    poll(watched, count, int(std::min<long long>(left.count(), pidfd.is_open() ? 1 << 30 : 5)));
    if (channels.from_child.is_open() && !read_available(channels.from_child.get(), message))
      channels.from_child.reset();
    if (channels.to_child.is_open() && !write_available(channels.to_child.get(), input))
      channels.to_child.reset();
  }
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

ChildOutcome run_program(const std::string& program, const std::vector<std::string>& args,
                         std::string_view input, std::chrono::milliseconds limit) {
  const auto deadline = std::chrono::steady_clock::now() + limit;
  Channels channels;
  if (!make_channels(channels)) return {};
  const pid_t child = spawn(program, args, channels.child_input.get(), channels.child_output.get());
  channels.child_input.reset(), channels.child_output.reset();
  if (child < 0) return {};
  std::string message;
  if (!exchange_until_end(child, input, channels, message, deadline)) {
    kill(child, SIGKILL);
    reap(child);
    ChildOutcome outcome;
    outcome.end = ChildOutcome::End::TimedOut;
    return outcome;
  }
  if (channels.from_child.is_open()) read_available(channels.from_child.get(), message);
  ChildOutcome outcome = reap(child);
  if (outcome.end == ChildOutcome::End::Exited) outcome.message = std::move(message);
  return outcome;
}

std::string own_executable() {
  return access("/proc/self/exe", X_OK) == 0 ? "/proc/self/exe" : "";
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
  return "no start (the program could not be started)";
}

} // namespace gb

#include "importers/assimp/assimp_guard.h"

#include "core/child_process.h"
#include "importers/assimp/assimp_internal.h"

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <optional>
#include <vector>

#include <unistd.h>

namespace gb {
namespace {

// The hidden command's exit statuses; any other end of the child is a crash.
constexpr int kRead = 0, kRefused = 3, kBadUsage = 2;

// Hostile files make Debian's libassimp abort (an ai_assert in the binary FBX tokenizer), hang,
// or leak what it had built before its error, which would end goldbridge (or every file of a
// batch). A hang is stopped here.
constexpr std::chrono::milliseconds import_time_limit{120'000};

std::optional<std::string>& chosen_program() {
  static std::optional<std::string> program;
  return program;
}

const std::string& guard_program() {
  if (chosen_program()) return *chosen_program();
  static const std::string from_environment = [] {
    const char* cli = std::getenv("GOLDBRIDGE_CLI");
    return std::string(cli ? cli : "");
  }();
  return from_environment;
}

std::string read_all(int fd) {
  std::string bytes;
  char buffer[1 << 16];
  for (;;) {
    const ssize_t got = read(fd, buffer, sizeof buffer);
    if (got > 0)
      bytes.append(buffer, size_t(got));
    else if (got == 0 || errno != EINTR)
      return bytes;
  }
}

void write_all(int fd, std::string_view text) {
  while (!text.empty()) {
    const ssize_t written = write(fd, text.data(), text.size());
    if (written <= 0 && errno != EINTR) return; // a message lost is only a less precise error
    if (written > 0) text.remove_prefix(size_t(written));
  }
}

} // namespace

void set_assimp_guard_program(std::string program) {
  chosen_program() = std::move(program);
}

[[noreturn]] void run_assimp_check(int argc, char** argv) {
  // Ctrl-C reaches this child too (the terminal signals the whole process group), but stopping
  // is the parent's decision: batch finishes its in-flight files. The alarm ends this process
  // at the time limit even when the parent is gone.
  std::signal(SIGINT, SIG_IGN);
  std::signal(SIGTERM, SIG_IGN);
  std::signal(SIGALRM, SIG_DFL);
  alarm(unsigned(import_time_limit.count() / 1000) + 5);
  // Standard output carries the message alone: whatever libassimp prints goes to stderr.
  const int message_out = dup(STDOUT_FILENO);
  dup2(STDERR_FILENO, STDOUT_FILENO);
  if (argc < 1 || argc > 2 || message_out < 0) _exit(kBadUsage);
  assimp_in::Context ctx;
  ctx.file = argv[0];
  if (argc == 2) ctx.folder = argv[1], ctx.external_files = true;
  const std::string bytes = read_all(STDIN_FILENO);
  int status = kRead;
  std::string error;
  { // The scene's destruction is part of the check: libassimp has crashed there.
    Assimp::Importer importer;
    try {
      if (!assimp_in::read_with_assimp(importer, bytes, ctx.file, ctx))
        error = importer.GetErrorString(), status = kRefused;
    } catch (const std::exception& e) {
      error = e.what(), status = kRefused;
    }
  }
  write_all(message_out, error);
  // _exit: no static destructors, and no leak check of what libassimp leaks after a parse
  // error in a sanitizer build (the leak is the library's and ends with this process).
  _exit(status);
}

namespace assimp_in {

void check_assimp_reads_it(const std::string& bytes, const std::string& name, const Context& ctx) {
  const std::string& program = guard_program();
  if (program.empty()) return; // no guard known: the import runs here alone
  std::vector<std::string> args{std::string(kAssimpCheckCommand), name};
  if (ctx.external_files) args.push_back(ctx.folder.string());
  const ChildOutcome trial = run_program(program, args, bytes, import_time_limit);
  if (trial.end == ChildOutcome::End::NotStarted) return; // as without a guard
  if (trial.end == ChildOutcome::End::Exited && trial.code == kRead) return;
  if (trial.end == ChildOutcome::End::Exited && trial.code == kRefused)
    ctx.fail("Assimp cannot read it: " + trial.message);
  ctx.fail("Assimp cannot read it: the import was stopped by " +
           describe_child_end(trial, import_time_limit) + " (a damaged or hostile file)");
}

} // namespace assimp_in
} // namespace gb

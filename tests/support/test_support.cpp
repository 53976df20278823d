#include "tests/support/test_support.h"

#include <array>
#include <cstdio>
#include <cstdlib>
#include <gtest/gtest.h>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

namespace gb::test {

namespace fs = std::filesystem;

fs::path source_dir() {
  return fs::path(GOLDBRIDGE_SOURCE_DIR);
}

fs::path corpus_dir_or_report(std::string* skip_reason) {
  const char* env = std::getenv("GOLDBRIDGE_CORPUS");
  if (env && *env) {
    fs::path dir(env);
    if (dir.is_relative()) dir = source_dir() / dir;
    if (!fs::is_directory(dir)) {
      ADD_FAILURE() << "GOLDBRIDGE_CORPUS is set to '" << env << "' but " << dir
                    << " is not a folder";
      return {};
    }
    return dir.lexically_normal();
  }
  fs::path fallback = (source_dir() / ".." / "shared" / "corpus").lexically_normal();
  if (fs::is_directory(fallback)) return fallback;
  *skip_reason = "GOLDBRIDGE_CORPUS is unset and " + fallback.string() + " does not exist";
  std::printf("skipping: %s\n", skip_reason->c_str());
  return {};
}

// CTest runs every test in a process of its own, several at once and in any order, so each
// process gets its own folder: two tests using the same scratch name can never meet. The folder
// is removed when every test of the process passed, and kept for inspection otherwise.
static fs::path process_scratch_root() {
  return fs::path(GOLDBRIDGE_BINARY_DIR) / "test-scratch" / ("p" + std::to_string(getpid()));
}

namespace {
class ScratchCleanup final : public ::testing::Environment {
public:
  void TearDown() override {
    if (::testing::UnitTest::GetInstance()->Passed()) {
      std::error_code ignored;
      fs::remove_all(process_scratch_root(), ignored);
    }
  }
};
// Registered before main runs the tests; GoogleTest owns and deletes the environment.
[[maybe_unused]] ::testing::Environment* const scratch_cleanup =
    ::testing::AddGlobalTestEnvironment(new ScratchCleanup);
} // namespace

fs::path scratch_dir(const std::string& name) {
  fs::path dir = process_scratch_root() / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

fs::path cli_path() {
  const char* env = std::getenv("GOLDBRIDGE_CLI");
  return env ? fs::path(env) : fs::path();
}

std::string quoted(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += (c == '\'') ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

RunResult run_shell(const std::string& command) {
  RunResult result;
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (!pipe) return result;
  std::array<char, 4096> buffer{};
  size_t n = 0;
  while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0)
    result.output.append(buffer.data(), n);
  int status = pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

RunResult run_cli(const std::string& arguments) {
  return run_shell(quoted(cli_path().string()) + " " + arguments);
}

} // namespace gb::test

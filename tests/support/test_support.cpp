#include "tests/support/test_support.h"

#include <array>
#include <cstdio>
#include <cstdlib>
#include <gtest/gtest.h>
#include <string>
#include <sys/wait.h>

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

fs::path scratch_dir(const std::string& name) {
  fs::path dir = fs::path(GOLDBRIDGE_BINARY_DIR) / "test-scratch" / name;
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

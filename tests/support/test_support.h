// Helpers every test uses: where the shared corpus is, and scratch folders.
#pragma once

#include <filesystem>
#include <string>

namespace gb::test {

// The shared corpus folder. GOLDBRIDGE_CORPUS (relative paths are taken from the project
// root) wins; when it is set and the folder is missing the calling test FAILS. When it is
// unset, ../shared/corpus beside the project is used if present; otherwise the test is
// skipped with a printed reason. Use through GB_REQUIRE_CORPUS.
// Returns an empty path when the test must stop (failure or skip already recorded).
std::filesystem::path corpus_dir_or_report(std::string* skip_reason);

// A fresh empty folder under the build tree, private to this test process (see the .cpp).
std::filesystem::path scratch_dir(const std::string& name);

// The project root (for fixtures/).
std::filesystem::path source_dir();

// Path to the built goldbridge executable (set by CTest), empty if unknown.
std::filesystem::path cli_path();

struct RunResult {
  int exit_code = -1;
  std::string output; // stdout and stderr together
};

// `text` single-quoted for the shell.
std::string quoted(const std::string& text);
// Runs a shell command line, capturing stdout and stderr together.
RunResult run_shell(const std::string& command);
// Runs the goldbridge executable with `arguments` (already quoted where needed).
RunResult run_cli(const std::string& arguments);

} // namespace gb::test

// Declares `const std::filesystem::path corpus` in the calling test, or stops it (skipped
// with the reason when the corpus is legitimately absent, failed when it should be there).
#define GB_REQUIRE_CORPUS(corpus)                                                                  \
  std::string corpus##_skip_reason;                                                                \
  const std::filesystem::path corpus = ::gb::test::corpus_dir_or_report(&corpus##_skip_reason);    \
  if (corpus.empty()) {                                                                            \
    if (!corpus##_skip_reason.empty()) GTEST_SKIP() << corpus##_skip_reason;                       \
    return;                                                                                        \
  }

// `goldbridge --version`: the project's version and those of the libraries it was built with,
// what a bug report or a packager needs to know.
#pragma once

#include <string>

namespace gb::cli {

// "goldbridge 0.1.0" then one "  <library> <version>" line per library, newline-terminated.
std::string version_text();

} // namespace gb::cli

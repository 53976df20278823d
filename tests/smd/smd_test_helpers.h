// Shared by the SMD tests: parse an inline text and check where it failed.
#pragma once

#include "importers/smd/smd_reader.h"

#include "core/error.h"

#include <gtest/gtest.h>
#include <string>

namespace gb::test {

// Parses `text` as "t.smd" and expects a gb::Error at line:column whose message contains
// `needle`.
inline void expect_smd_error(const std::string& text, int line, int column,
                             const std::string& needle) {
  try {
    parse_smd(text, "t.smd");
    ADD_FAILURE() << "no error for:\n" << text;
  } catch (const Error& error) {
    EXPECT_EQ(error.where().file, "t.smd");
    EXPECT_EQ(error.where().line, line) << error.what();
    EXPECT_EQ(error.where().column, column) << error.what();
    EXPECT_NE(std::string(error.what()).find(needle), std::string::npos) << error.what();
  }
}

// Counts warnings that start with `prefix` ("t.smd:12:") and contain `needle`.
inline int count_warnings(const Scene& scene, const std::string& prefix,
                          const std::string& needle) {
  int count = 0;
  for (const std::string& warning : scene.warnings)
    if (warning.rfind(prefix, 0) == 0 && warning.find(needle) != std::string::npos) ++count;
  return count;
}

} // namespace gb::test

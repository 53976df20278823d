// Damaged real files: whatever is cut, dropped or overwritten, the reader either returns a
// scene or throws gb::Error with a position; it never crashes or throws anything else.
#include "importers/smd/smd_reader.h"

#include "core/error.h"
#include "core/files.h"
#include "tests/support/test_support.h"

#include <gtest/gtest.h>
#include <random>

namespace gb {
namespace {

std::string mutate(const std::string& text, std::mt19937& random) {
  std::string damaged = text;
  const size_t at = random() % (text.size() + 1);
  switch (random() % 4) {
  case 0: // truncated anywhere
    damaged.resize(at);
    break;
  case 1: { // one line dropped
    const size_t begin = damaged.rfind('\n', at == 0 ? 0 : at - 1);
    const size_t end = damaged.find('\n', at);
    damaged.erase(begin == std::string::npos ? 0 : begin,
                  end == std::string::npos ? std::string::npos : end - begin);
    break;
  }
  case 2: // a byte overwritten with something an SMD holds
    if (at < damaged.size()) damaged[at] = " \t\r\n\"-.09e"[random() % 11];
    break;
  default: // a byte overwritten with anything
    if (at < damaged.size()) damaged[at] = char(random() % 256);
  }
  return damaged;
}

TEST(SmdMutation, DamagedFilesFailCleanly) {
  GB_REQUIRE_CORPUS(corpus);
  std::mt19937 random(2024);
  int errors = 0;
  for (const char* name :
       {"smd/triangle.smd", "smd/tripmine_boned_world.smd",
        "hl-sources/assimp_blend_additive/models/blend_additive/idle.smd",
        "hl-sources/assimp_blend_additive/models/blend_additive/triangles.smd"}) {
    const std::string text = read_file(corpus / name);
    for (int i = 0; i < 500; ++i) {
      const std::string damaged = mutate(text, random);
      try {
        parse_smd(damaged, name);
      } catch (const Error& error) {
        ++errors;
        ASSERT_EQ(error.where().file, name);
        ASSERT_GT(error.where().line, 0) << error.what();
        ASSERT_GT(error.where().column, 0) << error.what();
      }
    }
  }
  EXPECT_GT(errors, 300); // most damage is detected, not silently read
}

} // namespace
} // namespace gb

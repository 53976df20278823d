// Damaged corpus files (deterministic byte changes in the JSON and binary chunks) either read
// or fail with gb::Error naming the file: never a crash or another exception type.
#include "core/error.h"
#include "core/files.h"
#include "importers/gltf/gltf_reader.h"
#include "tests/gltf_import/gltf_import_support.h"
#include "tests/support/test_support.h"

#include <random>

#include <gtest/gtest.h>

namespace gb::test {
namespace {

void damage_and_read(const std::filesystem::path& original, int count) {
  const std::string bytes = read_file(original);
  const auto folder = scratch_dir("gltf_import_damaged_" + original.stem().string());
  std::mt19937 random(12345); // fixed seed: the same damage every run
  int errors = 0;
  for (int i = 0; i < count; ++i) {
    std::string damaged = bytes;
    const int changes = 1 + int(random() % 4);
    for (int c = 0; c < changes; ++c) damaged[random() % damaged.size()] = char(random() & 0xff);
    if (i % 10 == 0) damaged.resize(random() % damaged.size()); // some truncated too
    const auto file =
        write_text(folder / ("d" + std::to_string(i) + original.extension().string()), damaged);
    try {
      read_gltf(file, nullptr);
    } catch (const Error& e) {
      ++errors;
      EXPECT_NE(std::string(e.what()).find(file.filename().string()), std::string::npos)
          << e.what();
    } catch (const std::exception& e) {
      ADD_FAILURE() << file << ": not a gb::Error: " << e.what();
    }
  }
  EXPECT_GT(errors, 0);
}

TEST(GltfImportDamaged, BinaryAndTextFilesFailCleanly) {
  GB_REQUIRE_CORPUS(corpus);
  damage_and_read(corpus / "gltf/BoxAnimated/glTF-Binary/BoxAnimated.glb", 300);
  damage_and_read(corpus / "gltf/SimpleSkin/SimpleSkin.gltf", 300);
  damage_and_read(corpus / "gltf/quad_skin/quad_skin.glb", 300);
}

} // namespace
} // namespace gb::test

// parse_gltf, the glTF fuzz target's entry point: the same scene as read_gltf for a
// self-contained file, and no file system behind it.
#include "core/error.h"
#include "core/files.h"
#include "importers/gltf/gltf_reader.h"
#include "tests/support/test_support.h"

#include <gtest/gtest.h>

namespace {

using namespace gb;

std::span<const uint8_t> bytes_of(const std::string& text) {
  return {reinterpret_cast<const uint8_t*>(text.data()), text.size()};
}

TEST(ParseGltf, SameSceneAsReadGltf) {
  GB_REQUIRE_CORPUS(corpus);
  for (const char* file : {"gltf/BoxAnimated/glTF-Binary/BoxAnimated.glb", "gltf/Fox/Fox.glb"}) {
    SCOPED_TRACE(file);
    const Scene from_disk = read_gltf(corpus / file);
    const Scene from_memory = parse_gltf(bytes_of(read_file(corpus / file)), file);
    ASSERT_EQ(from_memory.bones.size(), from_disk.bones.size());
    ASSERT_EQ(from_memory.meshes.size(), from_disk.meshes.size());
    for (size_t m = 0; m < from_disk.meshes.size(); ++m)
      EXPECT_EQ(from_memory.meshes[m].triangles.size(), from_disk.meshes[m].triangles.size());
    EXPECT_EQ(from_memory.animations.size(), from_disk.animations.size());
    EXPECT_EQ(from_memory.images.size(), from_disk.images.size());
  }
}

TEST(ParseGltf, ExternalFilesAreNotRead) {
  GB_REQUIRE_CORPUS(corpus);
  // RiggedSimple.gltf keeps its buffer in RiggedSimple0.bin beside it.
  const std::string text = read_file(corpus / "gltf/RiggedSimple/glTF/RiggedSimple.gltf");
  try {
    parse_gltf(bytes_of(text), "rigged.gltf");
    ADD_FAILURE() << "an external buffer was found";
  } catch (const Error& e) {
    EXPECT_EQ(e.where().file, "rigged.gltf");
    EXPECT_NE(std::string(e.what()).find("RiggedSimple0.bin"), std::string::npos) << e.what();
  }
}

} // namespace

// Damaged files made here: each gives gb::Error naming the file and the fault, never a crash.
#include "core/error.h"
#include "importers/gltf/gltf_reader.h"
#include "tests/gltf_import/gltf_import_support.h"
#include "tests/support/test_support.h"

#include <gtest/gtest.h>

namespace gb::test {
namespace {

// One triangle: 3 float positions (36 bytes) as a data: URI.
const char* const kTriangleBuffer =
    "data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAA";

struct Parts {
  std::string accessor = R"({"bufferView":0,"componentType":5126,"count":3,"type":"VEC3"})";
  std::string view = R"({"buffer":0,"byteLength":36})";
  std::string extra = "";
};

std::string document(const Parts& p) {
  return std::string(R"({"asset":{"version":"2.0"},)") + p.extra +
         R"("scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],)"
         R"("meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],)"
         R"("accessors":[)" +
         p.accessor + R"(],"bufferViews":[)" + p.view + R"(],"buffers":[{"byteLength":36,"uri":")" +
         kTriangleBuffer + R"("}]})";
}

// The message read_gltf gives for `text`, empty when it reads.
std::string error_of(const std::string& name, const std::string& text) {
  const auto file = write_text(scratch_dir("gltf_import_bad") / name, text);
  try {
    read_gltf(file, nullptr);
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
    return e.what();
  }
  return "";
}

TEST(GltfImportMalformed, WellFormedBaseReads) {
  const auto file = write_text(scratch_dir("gltf_import_ok") / "ok.gltf", document(Parts{}));
  const Scene scene = read_gltf(file, nullptr);
  ASSERT_EQ(scene.meshes.size(), 1u);
  EXPECT_EQ(scene.meshes[0].triangles.size(), 1u);
}

TEST(GltfImportMalformed, AccessorPastBufferEnd) {
  Parts p;
  p.accessor = R"({"bufferView":0,"componentType":5126,"count":13,"type":"VEC3"})";
  const std::string e = error_of("past_end.gltf", document(p));
  EXPECT_NE(e.find("accessor 0 (POSITION of mesh 0 primitive 0)"), std::string::npos) << e;
  EXPECT_NE(e.find("bytes past the end"), std::string::npos) << e;
}

TEST(GltfImportMalformed, ViewPastBufferEnd) {
  Parts p;
  p.view = R"({"buffer":0,"byteOffset":12,"byteLength":36})";
  const std::string e = error_of("view_past_end.gltf", document(p));
  EXPECT_NE(e.find("past the end of buffer 0"), std::string::npos) << e;
}

TEST(GltfImportMalformed, BadStride) {
  Parts p;
  p.view = R"({"buffer":0,"byteLength":36,"byteStride":6})";
  const std::string e = error_of("stride.gltf", document(p));
  EXPECT_NE(e.find("byteStride"), std::string::npos) << e;
}

TEST(GltfImportMalformed, MissingBuffer) {
  Parts p;
  p.view = R"({"buffer":4,"byteLength":36})";
  const std::string e = error_of("missing_buffer.gltf", document(p));
  EXPECT_NE(e.find("buffer"), std::string::npos) << e;
}

TEST(GltfImportMalformed, MissingBufferView) {
  Parts p;
  p.accessor = R"({"bufferView":7,"componentType":5126,"count":3,"type":"VEC3"})";
  EXPECT_FALSE(error_of("missing_view.gltf", document(p)).empty());
}

TEST(GltfImportMalformed, IndexOutOfRange) {
  Parts p;
  // Bytes 12..23 hold the float 1.0 (0x3f800000) read as an index.
  p.accessor +=
      R"(,{"bufferView":0,"byteOffset":12,"componentType":5125,"count":3,"type":"SCALAR"})";
  std::string text = document(p);
  text.replace(text.find(R"("POSITION":0})"), 13, R"("POSITION":0},"indices":1)");
  const std::string e = error_of("bad_index.gltf", text);
  EXPECT_NE(e.find("out of range"), std::string::npos) << e;
}

TEST(GltfImportMalformed, UnsupportedRequiredExtension) {
  for (const char* name : {"KHR_draco_mesh_compression", "EXT_meshopt_compression",
                           "KHR_texture_basisu", "EXT_texture_webp"}) {
    Parts p;
    p.extra = std::string(R"("extensionsUsed":[")") + name + R"("],"extensionsRequired":[")" +
              name + R"("],)";
    const std::string e = error_of(std::string(name) + ".gltf", document(p));
    EXPECT_NE(e.find(name), std::string::npos) << e;
  }
}

TEST(GltfImportMalformed, InvalidJson) {
  EXPECT_FALSE(error_of("invalid.gltf", R"({"asset":{"version":"2.0"},"nodes":[)").empty());
  EXPECT_FALSE(error_of("empty.glb", "").empty());
  EXPECT_FALSE(error_of("truncated.glb", std::string("glTF\x02\0\0\0", 8)).empty());
}

TEST(GltfImportMalformed, MissingFile) {
  try {
    read_gltf(scratch_dir("gltf_import_missing") / "absent.gltf", nullptr);
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("absent.gltf"), std::string::npos) << e.what();
  }
}

} // namespace
} // namespace gb::test

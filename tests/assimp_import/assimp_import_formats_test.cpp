// Beyond OBJ and FBX: Collada (written here by Assimp's own exporter) and Assimp's Half-Life
// MDL reader, whose textures come as raw aiTexel data rather than compressed files.
#include "importers/assimp/assimp_reader.h"
#include "tests/assimp_import/assimp_import_support.h"
#include "tests/support/test_support.h"

#include <assimp/Exporter.hpp>
#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <gtest/gtest.h>

namespace gb::test {
namespace {

namespace fs = std::filesystem;

TEST(AssimpImportFormats, ColladaWrittenByAssimpReadsBack) {
  GB_REQUIRE_CORPUS(corpus);
  const fs::path source = corpus / "obj/concave_polygon/concave_polygon.obj";
  const fs::path dae = scratch_dir("assimp_collada") / "polygon.dae";
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(source.string(), aiProcess_Triangulate);
  ASSERT_NE(scene, nullptr);
  Assimp::Exporter exporter;
  ASSERT_EQ(exporter.Export(scene, "collada", dae.string()), AI_SUCCESS)
      << exporter.GetErrorString();
  const Scene original = read_assimp(source);
  const Scene collada = read_assimp(dae);
  expect_valid_scene(collada, "polygon.dae");
  EXPECT_EQ(triangle_count(collada), 64u);
  const Extents a = extents(corner_positions(original)), b = extents(corner_positions(collada));
  EXPECT_LT(glm::distance(a.min, b.min), 1e-5f);
  EXPECT_LT(glm::distance(a.max, b.max), 1e-5f);
}

TEST(AssimpImportFormats, RawTexelTexturesDecode) {
  GB_REQUIRE_CORPUS(corpus);
  // Assimp's HL1 reader expands the 8-bit palettised textures to raw texels.
  const Scene scene = read_assimp(corpus / "mdl/assimp-hl1/chrome_sphere.mdl");
  ASSERT_EQ(scene.images.size(), 1u);
  const Image& image = scene.images[0];
  EXPECT_EQ(image.format, PixelFormat::Rgba8);
  EXPECT_GT(image.width, 0);
  EXPECT_EQ(image.pixels.size(), size_t(image.width) * size_t(image.height) * 4);
  ASSERT_EQ(scene.materials.size(), 1u);
  EXPECT_EQ(scene.materials[0].image, 0);
}

} // namespace
} // namespace gb::test

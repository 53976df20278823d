// Raw aiTexel textures (Assimp's HL1 reader expands palettes to texels) come out as the
// palette says, top row first: compared with our own MDL reader's palettised image.
#include "core/file_source.h"
#include "importers/assimp/assimp_reader.h"
#include "importers/mdl/mdl_reader.h"
#include "importers/mdl/mdl_to_scene.h"
#include "tests/support/test_support.h"

#include <gtest/gtest.h>

namespace gb::test {
namespace {

TEST(AssimpImportVersusMdl, RawTexelsMatchThePalettisedTexture) {
  GB_REQUIRE_CORPUS(corpus);
  const auto file = corpus / "mdl/assimp-hl1/chrome_sphere.mdl";
  const Scene assimp = read_assimp(file);
  const Scene ours = mdl_to_scene(read_mdl(file, DiskFileSource()));
  ASSERT_EQ(assimp.images.size(), 1u);
  ASSERT_EQ(ours.images.size(), 1u);
  const Image& rgba = assimp.images[0];
  const Image& indexed = ours.images[0];
  ASSERT_EQ(indexed.format, PixelFormat::Indexed8);
  ASSERT_EQ(rgba.width, indexed.width);
  ASSERT_EQ(rgba.height, indexed.height);
  for (size_t p = 0; p < indexed.pixels.size(); ++p)
    for (size_t c = 0; c < 3; ++c)
      ASSERT_EQ(rgba.pixels[p * 4 + c], indexed.palette[indexed.pixels[p] * 3 + c]) << p;
}

} // namespace
} // namespace gb::test

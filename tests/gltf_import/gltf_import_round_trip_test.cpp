// Our glTF writer's export of corpus MDLs (read_mdl -> mdl_to_scene -> write_gltf) reads back
// with the same bones, animations, triangles and game data.
#include "core/coordinates.h"
#include "core/file_source.h"
#include "exporters/gltf/gltf_writer.h"
#include "importers/gltf/gltf_reader.h"
#include "importers/mdl/mdl_reader.h"
#include "importers/mdl/mdl_to_scene.h"
#include "tests/gltf_import/gltf_import_support.h"
#include "tests/support/test_support.h"

#include <gtest/gtest.h>

namespace gb::test {
namespace {

void expect_same_model(const Scene& source, const Scene& back) {
  ASSERT_EQ(back.bones.size(), source.bones.size());
  for (size_t b = 0; b < source.bones.size(); ++b) {
    EXPECT_EQ(back.bones[b].name, source.bones[b].name);
    EXPECT_EQ(back.bones[b].parent, source.bones[b].parent);
  }
  ASSERT_EQ(back.animations.size(), source.animations.size());
  for (size_t a = 0; a < source.animations.size(); ++a) {
    EXPECT_EQ(back.animations[a].frame_count(), source.animations[a].frame_count()) << a;
    EXPECT_EQ(back.animations[a].name, source.animations[a].name);
  }
  EXPECT_EQ(triangle_count(back), triangle_count(source));
  EXPECT_EQ(back.materials.size(), source.materials.size());
  EXPECT_EQ(back.game.sequences.size(), source.game.sequences.size());
  ASSERT_EQ(back.game.body_parts.size(), source.game.body_parts.size());
  for (size_t p = 0; p < source.game.body_parts.size(); ++p) {
    const auto& a = source.game.body_parts[p].models;
    const auto& b = back.game.body_parts[p].models;
    ASSERT_EQ(b.size(), a.size());
    for (size_t m = 0; m < a.size(); ++m) {
      EXPECT_EQ(b[m].name, a[m].name);
      // Same mesh, by name (the reader numbers meshes by node).
      ASSERT_EQ(b[m].mesh < 0, a[m].mesh < 0);
      if (a[m].mesh >= 0) {
        EXPECT_EQ(back.meshes.at(size_t(b[m].mesh)).name, source.meshes.at(size_t(a[m].mesh)).name);
      }
    }
  }
  EXPECT_EQ(back.game.attachments.size(), source.game.attachments.size());
  EXPECT_LT(glm::length(back.game.eye_position - source.game.eye_position), 1e-3f);
  for (size_t s = 0; s < source.game.sequences.size(); ++s)
    EXPECT_EQ(back.game.sequences[s].blends.size(), source.game.sequences[s].blends.size());
}

void round_trip(const std::filesystem::path& mdl, const std::string& ext) {
  SCOPED_TRACE(mdl.string() + " as " + ext);
  const Scene source = mdl_to_scene(read_mdl(mdl, DiskFileSource()));
  const auto out = scratch_dir("gltf_import_round_trip") / (mdl.stem().string() + ext);
  write_gltf(source, out, GltfWriteOptions{});
  Scene back = read_gltf(out, nullptr);
  convert_coordinates(back, source.coordinates);
  expect_same_model(source, back);
}

TEST(GltfImportRoundTrip, CorpusModelsReadBack) {
  GB_REQUIRE_CORPUS(corpus);
  for (const char* name : {"man.mdl", "chrome_sphere.mdl", "blend_additive.mdl",
                           "duplicate_bodyparts.mdl", "sequence_transitions.mdl"})
    round_trip(corpus / "mdl/assimp-hl1" / name, ".glb");
  round_trip(corpus / "mdl/assimp-hl1/man.mdl", ".gltf");
}

bool same_triangle(const Triangle& a, const Triangle& b) {
  for (size_t c = 0; c < 3; ++c)
    if (glm::length(a.corners[c].position - b.corners[c].position) > 1e-3f ||
        glm::length(a.corners[c].uv - b.corners[c].uv) > 1e-5f ||
        a.corners[c].bone != b.corners[c].bone)
      return false;
  return true;
}

// Vertices come back where the rest pose shows them, in Half-Life units, with their bone and
// uv (the writer groups triangles by material, so they are matched, not compared in order).
TEST(GltfImportRoundTrip, ManGeometryInPlace) {
  GB_REQUIRE_CORPUS(corpus);
  const Scene source = mdl_to_scene(read_mdl(corpus / "mdl/assimp-hl1/man.mdl", DiskFileSource()));
  const auto out = scratch_dir("gltf_import_man") / "man.glb";
  write_gltf(source, out, GltfWriteOptions{});
  Scene back = read_gltf(out, nullptr);
  convert_coordinates(back, source.coordinates);
  ASSERT_EQ(back.meshes.size(), source.meshes.size());
  for (size_t m = 0; m < source.meshes.size(); ++m) {
    ASSERT_EQ(back.meshes[m].triangles.size(), source.meshes[m].triangles.size());
    size_t matched = 0;
    for (const Triangle& a : source.meshes[m].triangles)
      for (const Triangle& b : back.meshes[m].triangles)
        if (same_triangle(a, b)) {
          ++matched;
          break;
        }
    EXPECT_EQ(matched, source.meshes[m].triangles.size()) << "mesh " << m;
  }
}

} // namespace
} // namespace gb::test

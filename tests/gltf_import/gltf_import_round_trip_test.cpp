// Our glTF writer's export of corpus MDLs (read_mdl -> mdl_to_scene -> write_gltf) reads back
// with the same bones, animations, triangles and game data.
#include "core/coordinates.h"
#include "core/file_source.h"
#include "core/math.h"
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

// Effective model-space bone matrices of a frame (absent bones at their default pose).
std::vector<glm::mat4> frame_worlds(const Scene& scene, const Animation& a, int frame) {
  std::vector<BonePose> poses;
  for (size_t b = 0; b < scene.bones.size(); ++b) {
    const bool present = a.bone_present.empty() || a.bone_present[b];
    poses.push_back(present ? a.pose(frame, int(b)) : scene.bones[b].rest);
  }
  return world_matrices(scene.bones, poses);
}

// A Half-Life model-space matrix in glTF's frame: B M B^-1, translation in metres.
glm::mat4 to_gltf_frame(const glm::mat4& m, float metres_per_unit) {
  const glm::mat3 b = basis_change(UpAxis::Z, UpAxis::Y);
  glm::mat4 out(b * glm::mat3(m) * glm::transpose(b));
  out[3] = glm::vec4(b * glm::vec3(m[3]) * metres_per_unit, 1.0f);
  return out;
}

// Every frame of every animation poses the skeleton as before (the linear movement the writer
// restored into the walk is taken out again). Compared in glTF's frame (the source's matrices
// turned), so that only the reader is measured: convert_coordinates' Euler extraction is not
// exact at gimbal lock (man's bones sit at exactly 90 degrees).
TEST(GltfImportRoundTrip, ManAnimationsPoseAsBefore) {
  GB_REQUIRE_CORPUS(corpus);
  const Scene source = mdl_to_scene(read_mdl(corpus / "mdl/assimp-hl1/man.mdl", DiskFileSource()));
  const auto out = scratch_dir("gltf_import_man_poses") / "man.glb";
  write_gltf(source, out, GltfWriteOptions{});
  const Scene back = read_gltf(out, nullptr);
  ASSERT_EQ(back.animations.size(), source.animations.size());
  float worst = 0.0f;
  for (size_t a = 0; a < source.animations.size(); ++a) {
    ASSERT_EQ(back.animations[a].frame_count(), source.animations[a].frame_count());
    for (int f = 0; f < source.animations[a].frame_count(); ++f) {
      const auto want = frame_worlds(source, source.animations[a], f);
      const auto got = frame_worlds(back, back.animations[a], f);
      for (size_t b = 0; b < want.size(); ++b) {
        const glm::mat4 w = to_gltf_frame(want[b], 0.0254f);
        for (int c = 0; c < 4; ++c) worst = std::max(worst, glm::length(w[c] - got[b][c]));
      }
    }
  }
  EXPECT_LT(worst, 1e-4f); // metres (and rotation matrix entries)
}

} // namespace
} // namespace gb::test

// mdl_to_scene on man.mdl (+ manT.mdl, man01.mdl). Expected values: mdl_expected_values.py and
// the struct.unpack snippet quoted below, plus coordinates.md §1/§6 for frames and winding.
#include "core/file_source.h"
#include "core/math.h"
#include "importers/mdl/mdl_reader.h"
#include "importers/mdl/mdl_to_scene.h"
#include "tests/support/test_support.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

namespace {

using namespace gb;

Scene man_scene(const std::filesystem::path& corpus) {
  return mdl_to_scene(read_mdl(corpus / "mdl/assimp-hl1/man.mdl", DiskFileSource()));
}

TEST(MdlToScene, BonesMeshesMaterialsAndBodyParts) {
  GB_REQUIRE_CORPUS(corpus);
  const Scene scene = man_scene(corpus);
  ASSERT_EQ(scene.bones.size(), 8u);
  EXPECT_EQ(scene.bones[4].name, "Spine");
  EXPECT_EQ(scene.bones[4].parent, 1);
  EXPECT_NEAR(scene.bones[0].rest.rotation.x, 1.570796, 1e-6);
  ASSERT_EQ(scene.meshes.size(), 4u);
  EXPECT_EQ(scene.meshes[0].triangles.size(), 60u);
  EXPECT_EQ(scene.meshes[3].triangles.size(), 112u);
  EXPECT_EQ(scene.meshes[3].name, "reference_head3");
  ASSERT_EQ(scene.materials.size(), 5u);
  EXPECT_EQ(scene.materials[4].name, "LowerBody_Purple.bmp");
  EXPECT_EQ(scene.materials[4].image, 4);
  ASSERT_EQ(scene.images.size(), 5u);
  EXPECT_EQ(scene.images[0].format, PixelFormat::Indexed8);
  EXPECT_EQ(scene.images[0].width, 28);
  EXPECT_EQ(scene.images[1].pixels[0], 210);
  ASSERT_EQ(scene.game.body_parts.size(), 2u);
  ASSERT_EQ(scene.game.body_parts[1].models.size(), 3u);
  EXPECT_EQ(scene.game.body_parts[1].models[1].mesh, 2);
  // Skin families {0,1,2} / {3,4,2}: slots 0 and 1 are replaced.
  ASSERT_EQ(scene.game.texture_groups.size(), 1u);
  EXPECT_EQ(scene.game.texture_groups[0].families, (std::vector<std::vector<int>>{{0, 1}, {3, 4}}));
}

TEST(MdlToScene, FirstTriangleUvAndWinding) {
  GB_REQUIRE_CORPUS(corpus);
  const Scene scene = man_scene(corpus);
  // struct.unpack: submodel 0 mesh 0 first command is a strip of 4 starting with corners
  // (vert 2, s 8, t 24), (vert 1, s 16, t 24), (vert 0, s 8, t 31); skinref 0 -> texture 0
  // (28 x 32). Reversed: corners 0, 2, 1; u = s/28, v = 1 - t/32.
  const Triangle& t = scene.meshes[0].triangles[0];
  EXPECT_EQ(t.material, 0);
  EXPECT_NEAR(t.corners[0].uv.x, 8.0 / 28, 1e-6);
  EXPECT_NEAR(t.corners[0].uv.y, 1 - 24.0 / 32, 1e-6);
  EXPECT_NEAR(t.corners[1].uv.y, 1 - 31.0 / 32, 1e-6);
  EXPECT_NEAR(t.corners[2].uv.x, 16.0 / 28, 1e-6);
  // coordinates.md §6: every stored triangle of the assimp models is clockwise against its
  // vertex normals, so after re-winding every one must be counter-clockwise.
  int checked = 0;
  for (const Mesh& mesh : scene.meshes)
    for (const Triangle& tri : mesh.triangles) {
      const glm::vec3 face = glm::cross(tri.corners[1].position - tri.corners[0].position,
                                        tri.corners[2].position - tri.corners[0].position);
      if (glm::length(face) < 1e-6f) continue;
      const glm::vec3 normal =
          tri.corners[0].normal + tri.corners[1].normal + tri.corners[2].normal;
      EXPECT_GT(glm::dot(face, normal), 0.0f) << mesh.name;
      ++checked;
    }
  EXPECT_GT(checked, 150);
}

TEST(MdlToScene, AnimationsAreInTheSmdFrame) {
  GB_REQUIRE_CORPUS(corpus);
  const Scene scene = man_scene(corpus);
  // 3 sequences, arms_up has 4 blends: 1 + 1 + 4 animations.
  ASSERT_EQ(scene.animations.size(), 6u);
  ASSERT_EQ(scene.game.sequences.size(), 3u);
  EXPECT_EQ(scene.game.sequences[2].blends, (std::vector<int>{2, 3, 4, 5}));
  EXPECT_EQ(scene.animations[3].name, "arms_up_blend1");
  EXPECT_EQ(scene.animations[1].frame_count(), 26);
  // The `reference` sequence repeats the reference pose (coordinates.md §1): un-turned, every
  // bone's model-space position equals the bind pose.
  const Animation& reference = scene.animations[0];
  std::vector<BonePose> frame0;
  for (int b = 0; b < reference.bone_count; ++b) frame0.push_back(reference.pose(0, b));
  const auto posed = world_matrices(scene.bones, frame0);
  const auto rest = rest_world_matrices(scene.bones);
  for (size_t b = 0; b < posed.size(); ++b)
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(posed[b][3][k], rest[b][3][k], 2e-3) << b;
  EXPECT_NEAR(reference.pose(0, 0).rotation.z, 0.0, 1e-3);
  const Sequence& walk = scene.game.sequences[1];
  EXPECT_TRUE(walk.loop);
  EXPECT_EQ(walk.activity, 3);
  ASSERT_EQ(walk.events.size(), 2u);
  EXPECT_EQ(walk.events[0].options, "common/npc_step1.wav");
  // struct.unpack: arms_up blendtype (16, 0), blendstart (-30, 0), blendend (30, 0).
  EXPECT_EQ(scene.game.sequences[2].blend_axes[0].type, 16u);
  EXPECT_EQ(scene.game.sequences[2].blend_axes[0].start, -30.0f);
  EXPECT_EQ(scene.game.sequences[2].blend_axes[0].end, 30.0f);
  EXPECT_EQ(scene.game.sequence_groups.size(), 2u);
}

TEST(MdlToScene, GameData) {
  GB_REQUIRE_CORPUS(corpus);
  const Scene scene = man_scene(corpus);
  EXPECT_EQ(scene.game.model_name, "../../compiled_models/man.mdl");
  EXPECT_EQ(scene.game.eye_position, glm::vec3(0, 0, 72)); // stored (-0, 0, 72)
  EXPECT_EQ(scene.game.bbox_min, glm::vec3(-16, -16, 0));
  ASSERT_EQ(scene.game.controllers.size(), 3u);
  EXPECT_EQ(scene.game.controllers[1].bone, "Neck");
  EXPECT_EQ(scene.game.controllers[1].channel, 1);
  EXPECT_EQ(scene.game.controllers[1].type, 32u);
  ASSERT_EQ(scene.game.attachments.size(), 2u);
  EXPECT_EQ(scene.game.attachments[0].bone, "LeftArm");
  EXPECT_EQ(scene.game.hitboxes.size(), 6u);
  EXPECT_TRUE(scene.game.external_textures);
}

TEST(MdlToScene, EveryCorpusModelConverts) {
  GB_REQUIRE_CORPUS(corpus);
  for (const char* dir : {"mdl/ns", "reference-mdl"})
    for (const auto& entry : std::filesystem::recursive_directory_iterator(corpus / dir)) {
      if (entry.path().extension() != ".mdl") continue;
      SCOPED_TRACE(entry.path().string());
      const compiled::Model model = read_mdl(entry.path(), DiskFileSource());
      EXPECT_NO_THROW(mdl_to_scene(model));
    }
}

} // namespace

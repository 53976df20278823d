// The SMD writer: studiomdl's form (LF, version 1, no blank lines, quoted bone names), lossless
// floats, weight links, and refusal of scenes an SMD cannot carry.
#include "exporters/smd/smd_writer.h"
#include "importers/smd/smd_reader.h"

#include "core/error.h"

#include <bit>
#include <cfloat>
#include <gtest/gtest.h>

namespace gb {
namespace {

Vertex vertex(int bone, glm::vec3 position, glm::vec2 uv) {
  Vertex v;
  v.bone = bone;
  v.position = position;
  v.normal = {0.0f, 0.6f, 0.8f};
  v.uv = uv;
  return v;
}

// Two bones (one with a space in its name), two materials, awkward floats.
Scene small_scene() {
  Scene scene;
  scene.bones.push_back(
      {"Bip01 Pelvis", -1, {{1.0f / 3.0f, -0.0f, 1e-8f}, {0.1f, 0.2f, 3.0f}}, false});
  scene.bones.push_back({"tip", 0, {{123456.789f, 1e-40f, -FLT_MAX}, {0, 0, 0}}, false});
  scene.materials.push_back({"skin one.bmp", -1, 0, glm::vec4(1.0f)});
  scene.materials.push_back({"none.quak", -1, 0, glm::vec4(1.0f)});
  Mesh mesh;
  mesh.name = "body";
  mesh.bind_pose = {scene.bones[0].rest, scene.bones[1].rest};
  Triangle a;
  a.material = 0;
  a.corners = {vertex(0, {0, 0, 0}, {0, 0}), vertex(1, {1, 0, 0}, {1, 0}),
               vertex(1, {0.7f, 2.1f, -5.3f}, {0.123456789f, 0.9f})};
  a.corners[1].weights = {{0, 0.25f}, {1, 0.75f}};
  Triangle b = a;
  b.material = 1;
  b.corners[0].weights = {{1, 1.0f}};
  mesh.triangles = {a, b};
  scene.meshes.push_back(mesh);
  return scene;
}

TEST(SmdWriter, ReferenceLayoutIsWhatStudiomdlReads) {
  const std::string text = write_smd_reference(small_scene(), 0);
  EXPECT_EQ(text.rfind(
                "version 1\nnodes\n0 \"Bip01 Pelvis\" -1\n1 \"tip\" 0\nend\nskeleton\ntime 0\n", 0),
            0u)
      << text;
  EXPECT_EQ(text.find('\r'), std::string::npos);
  EXPECT_EQ(text.find("\n\n"), std::string::npos);
  EXPECT_NE(text.find("\ntriangles\nskin one.bmp\n0 0.000000 0.000000 0.000000 0.000000 0.600000 "
                      "0.800000 0.000000 0.000000\n"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("\nnone.quak\n"), std::string::npos);
  EXPECT_EQ(text.substr(text.size() - 5), "\nend\n");
  // Default mode: no weight links.
  EXPECT_EQ(text.find(" 0.250000"), std::string::npos);
}

TEST(SmdWriter, LosslessReferenceRoundTripIsBitExact) {
  const Scene scene = small_scene();
  const std::string text = write_smd_reference(scene, 0, {.lossless = true, .weight_links = true});
  const Scene back = parse_smd(text, "body.smd");
  EXPECT_EQ(back.bones, scene.bones);
  EXPECT_EQ(back.meshes, scene.meshes);
  EXPECT_EQ(back.materials, scene.materials);
  EXPECT_TRUE(back.warnings.empty());
  EXPECT_EQ(std::bit_cast<uint32_t>(back.bones[0].rest.position.y), std::bit_cast<uint32_t>(-0.0f));
  EXPECT_EQ(back.bones[1].rest.position.y, 1e-40f);
  EXPECT_EQ(back.bones[1].rest.position.z, -FLT_MAX);
  // The weights are written only when asked for.
  EXPECT_NE(text.find(" 2 0 0.25 1 0.75\n"), std::string::npos) << text;
  const Scene rigid = parse_smd(write_smd_reference(scene, 0, {.lossless = true}), "body.smd");
  EXPECT_TRUE(rigid.meshes[0].triangles[0].corners[1].weights.empty());
  EXPECT_EQ(rigid.meshes[0].triangles[0].corners[1].bone, 1);
}

TEST(SmdWriter, DefaultModeKeepsSixDecimals) {
  const Scene back = parse_smd(write_smd_reference(small_scene(), 0), "body.smd");
  EXPECT_EQ(back.bones[0].rest.position.x, 0.333333f);
  EXPECT_EQ(back.meshes[0].triangles[0].corners[2].uv.x, 0.123457f);
}

TEST(SmdWriter, AnimationRoundTripAndAbsentBonesAtRest) {
  Scene scene = small_scene();
  Animation animation;
  animation.name = "walk";
  animation.first_frame = -3;
  animation.bone_count = 2;
  animation.bone_present = {1, 0};
  for (int frame = 0; frame < 4; ++frame) {
    animation.poses.push_back(
        {{float(frame) * 0.1f, 2.0f, 3.0f}, {0.0f, float(frame) / 7.0f, 0.0f}});
    animation.poses.push_back({}); // not animated: the writer must use the rest pose instead
  }
  scene.animations.push_back(animation);
  const std::string text = write_smd_animation(scene, 0, {.lossless = true});
  EXPECT_EQ(text.find("triangles"), std::string::npos);
  EXPECT_NE(text.find("\ntime -3\n0 0 2 3 0 0 0\n"), std::string::npos) << text;
  EXPECT_NE(text.find("\ntime 0\n"), std::string::npos);
  const Scene back = parse_smd(text, "walk.smd");
  ASSERT_EQ(back.animations.size(), 1u);
  const Animation& read = back.animations[0];
  EXPECT_EQ(read.first_frame, -3);
  ASSERT_EQ(read.frame_count(), 4);
  for (int frame = 0; frame < 4; ++frame) {
    EXPECT_EQ(read.pose(frame, 0), animation.pose(frame, 0));
    EXPECT_EQ(read.pose(frame, 1), scene.bones[1].rest);
  }
  EXPECT_TRUE(back.warnings.empty());
}

TEST(SmdWriter, RefusesWhatAnSmdCannotCarry) {
  Scene scene = small_scene();
  EXPECT_THROW(write_smd_reference(scene, 1), Error);
  EXPECT_THROW(write_smd_animation(scene, 0), Error);
  Scene quoted = scene;
  quoted.bones[1].name = "a \"b\"";
  EXPECT_THROW(write_smd_reference(quoted, 0), Error);
  Scene end_texture = scene;
  end_texture.materials[1].name = "END";
  EXPECT_THROW(write_smd_reference(end_texture, 0), Error);
  Scene bad_material = scene;
  bad_material.meshes[0].triangles[1].material = 5;
  EXPECT_THROW(write_smd_reference(bad_material, 0), Error);
  Scene bad_bone = scene;
  bad_bone.meshes[0].triangles[0].corners[2].bone = 2;
  EXPECT_THROW(write_smd_reference(bad_bone, 0), Error);
  Scene bad_parent = scene;
  bad_parent.bones[0].parent = 1;
  EXPECT_THROW(write_smd_reference(bad_parent, 0), Error);
}

} // namespace
} // namespace gb

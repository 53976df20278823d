// Safe names, texture names, missing uvs and sequences made from animations.
#include "core/to_goldsrc/missing_uvs.h"
#include "core/to_goldsrc/safe_names.h"
#include "core/to_goldsrc/sequences_from_animations.h"
#include "core/to_goldsrc/texture_names.h"

#include <gtest/gtest.h>

#include <cmath>

#include <glm/geometric.hpp>

namespace gb {
namespace {

Scene two_bone_scene() {
  Scene scene;
  scene.bones = {{"root", -1, {}}, {"arm", 0, {{0, 0, 10}, {0, 0, 0}}}};
  return scene;
}

Animation animation(const Scene& scene, const std::string& name, int frames, float bend_last,
                    float root_travel) {
  Animation a;
  a.name = name;
  a.fps = 24.0f;
  a.bone_count = int(scene.bones.size());
  a.bone_present.assign(scene.bones.size(), 1);
  for (int f = 0; f < frames; ++f) {
    const float t = frames > 1 ? float(f) / float(frames - 1) : 0.0f;
    a.poses.push_back({{0, -root_travel * t, 0}, {0, 0, 0}});
    const float bend = f == frames - 1 ? bend_last : 0.7f * std::sin(t * 3.14159f);
    a.poses.push_back({{0, 0, 10}, {bend, 0, 0}});
  }
  return a;
}

TEST(SafeNames, KeepsTheSafeCharactersAndCuts) {
  EXPECT_EQ(safe_name("Walk Cycle (v2)", 31, "x"), "Walk_Cycle__v2_");
  EXPECT_EQ(safe_name("", 31, "sequence"), "sequence");
  EXPECT_EQ(safe_name(std::string(40, 'a'), 31, "x").size(), 31u);
}

TEST(SafeNames, UniqueIgnoringCaseAndWithinLength) {
  std::vector<std::string> names{"walk", "Walk", "walk", std::string(31, 'b'),
                                 std::string(31, 'b')};
  make_names_unique(names, 31);
  EXPECT_EQ(names[0], "walk");
  EXPECT_EQ(names[1], "Walk_2");
  EXPECT_EQ(names[2], "walk_3");
  EXPECT_EQ(names[4], std::string(29, 'b') + "_2");
}

TEST(TextureNames, BmpNamesSafeAndUnique) {
  Scene scene;
  scene.materials = {{"skin.png", 0}, {"Material.001", -1}, {"skin.jpg", -1}, {"a b.BMP", -1}};
  scene.images.resize(1);
  name_textures_for_goldsrc(scene);
  EXPECT_EQ(scene.materials[0].name, "skin.bmp");
  EXPECT_EQ(scene.materials[1].name, "Material.001.bmp");
  EXPECT_EQ(scene.materials[2].name, "skin_2.bmp");
  EXPECT_EQ(scene.materials[3].name, "a_b.bmp");
  EXPECT_EQ(scene.images[0].name, "skin.bmp");
}

TEST(MissingUvs, BoxProjectionCoversTheMeshOnce) {
  Scene scene;
  Mesh mesh;
  Triangle top, side;
  top.corners[0].position = {0, 0, 4};
  top.corners[1].position = {8, 0, 4};
  top.corners[2].position = {8, 4, 4};
  side.corners[0].position = {0, 0, 0};
  side.corners[1].position = {8, 0, 0};
  side.corners[2].position = {8, 0, 4};
  mesh.triangles = {top, side};
  scene.meshes = {mesh};
  ASSERT_TRUE(mesh_lacks_uvs(scene.meshes[0]));
  std::vector<std::string> report;
  make_missing_uvs(scene, &report);
  EXPECT_FALSE(mesh_lacks_uvs(scene.meshes[0]));
  EXPECT_EQ(report.size(), 1u);
  // Top face projected on x, y; side face (normal -Y) on x, z; extent 8 scales to [0, 1].
  EXPECT_EQ(scene.meshes[0].triangles[0].corners[2].uv, glm::vec2(1.0f, 0.5f));
  EXPECT_EQ(scene.meshes[0].triangles[1].corners[2].uv, glm::vec2(1.0f, 0.5f));
  // A mesh that has uvs is left alone.
  make_missing_uvs(scene, &report);
  EXPECT_EQ(report.size(), 1u);
}

TEST(Sequences, OnePerAnimationWithSafeNamesRatesAndLoops) {
  Scene scene = two_bone_scene();
  scene.animations.push_back(animation(scene, "Armature|walk", 25, 0.0f, 60.0f));
  scene.animations.push_back(animation(scene, "Armature|wave", 10, 0.9f, 0.0f));
  scene.animations.push_back(animation(scene, "Armature|walk", 5, 0.0f, 0.0f));
  std::vector<std::string> report;
  add_sequences_for_animations(scene, &report);
  ASSERT_EQ(scene.game.sequences.size(), 3u);
  EXPECT_EQ(scene.game.sequences[0].name, "Armature_walk");
  EXPECT_EQ(scene.game.sequences[1].name, "Armature_wave");
  EXPECT_EQ(scene.game.sequences[2].name, "Armature_walk_2");
  EXPECT_TRUE(scene.game.sequences[0].loop) << "root travel is not compared";
  // ...it is extracted instead (issue #17): the walk travels and otherwise loops.
  EXPECT_EQ(scene.game.sequences[0].motion, uint32_t(kMotionLX | kMotionLY));
  EXPECT_EQ(scene.game.sequences[1].motion, 0u);
  EXPECT_FALSE(scene.game.sequences[1].loop) << "ends bent";
  EXPECT_EQ(scene.game.sequences[1].fps, 24.0f);
  EXPECT_EQ(scene.game.sequences[1].blends, std::vector<int>{1});
  EXPECT_EQ(report.size(), 4u); // three sequences and the walk's travel
}

TEST(Sequences, RestPoseIdleWhenThereAreNoAnimationsAndNothingWhenSequencesExist) {
  Scene scene = two_bone_scene();
  add_sequences_for_animations(scene, nullptr);
  ASSERT_EQ(scene.game.sequences.size(), 1u);
  EXPECT_EQ(scene.game.sequences[0].name, "idle");
  ASSERT_EQ(scene.animations.size(), 1u);
  EXPECT_EQ(scene.animations[0].frame_count(), 1);
  EXPECT_EQ(scene.animations[0].pose(0, 1), scene.bones[1].rest);
  scene.animations.push_back(animation(scene, "more", 3, 0.0f, 0.0f));
  add_sequences_for_animations(scene, nullptr);
  EXPECT_EQ(scene.game.sequences.size(), 1u);
}

} // namespace
} // namespace gb

namespace gb {
namespace {

TEST(Sequences, BonesTheSourceDoesNotAnimateStayAtRest) {
  Scene scene = two_bone_scene();
  Animation a = animation(scene, "wave", 3, 0.5f, 0.0f);
  a.bone_present[0] = 0;
  for (int f = 0; f < 3; ++f) a.pose(f, 0) = {{9, 9, 9}, {}};
  scene.animations = {a};
  pose_every_bone(scene);
  EXPECT_EQ(scene.animations[0].bone_present, (std::vector<uint8_t>{1, 1}));
  for (int f = 0; f < 3; ++f) EXPECT_EQ(scene.animations[0].pose(f, 0), scene.bones[0].rest);
  EXPECT_EQ(scene.animations[0].pose(2, 1).rotation.x, 0.5f);
}

} // namespace
} // namespace gb

namespace gb {
namespace {

// A stair climb ends higher than it starts: the vertical travel is extracted too (LZ).
TEST(RootMotion, ClipEndingHigherGetsLzAndNoneRemovesTheTravel) {
  const auto climb = [](const Scene& scene) {
    Animation a;
    a.name = "climb";
    a.bone_count = int(scene.bones.size());
    a.bone_present.assign(scene.bones.size(), 1);
    for (int f = 0; f < 11; ++f) {
      a.poses.push_back({{0, -3.0f * float(f), 1.5f * float(f)}, {0, 0, 0}});
      a.poses.push_back({{0, 0, 10}, {0.3f * std::sin(float(f) * 3.14159f / 10.0f), 0, 0}});
    }
    return a;
  };
  Scene scene = two_bone_scene();
  scene.animations.push_back(climb(scene));
  std::vector<std::string> report;
  add_sequences_for_animations(scene, &report);
  ASSERT_EQ(scene.game.sequences.size(), 1u);
  EXPECT_TRUE(scene.game.sequences[0].loop);
  EXPECT_EQ(scene.game.sequences[0].motion, uint32_t(kMotionLX | kMotionLY | kMotionLZ));
  ASSERT_EQ(report.size(), 2u);
  EXPECT_NE(report[1].find("extracted as LX LY LZ"), std::string::npos) << report[1];

  Scene in_place = two_bone_scene();
  in_place.animations.push_back(climb(in_place));
  add_sequences_for_animations(in_place, nullptr, MotionMode::None);
  EXPECT_TRUE(in_place.game.sequences[0].loop);
  EXPECT_EQ(in_place.game.sequences[0].motion, 0u);
  const Animation& a = in_place.animations[0];
  EXPECT_LT(glm::distance(a.pose(10, 0).position, a.pose(0, 0).position), 1e-4f);
}

} // namespace
} // namespace gb

// Controllers, attachments and hitboxes (§8.6, §9).
#include "core/error.h"
#include "exporters/mdl/sequence_steps.h"
#include "test_scenes.h"

#include <gtest/gtest.h>

namespace gb::compile {
namespace {

Scene linked_scene() {
  Scene scene;
  scene.bones = {test::make_bone("Root", -1), test::make_bone("Neck", 0, {0, 0, 10}),
                 test::make_bone("Thin", 0, {0, 0, 0})};
  test::add_body(scene, {0, 1, 2});
  return scene;
}

// compile_geometry's part: a box from (-2,-3,0) to (2,3,5) on Root, a thin sliver on Thin.
compiled::Model geometry(const BoneTable& table) {
  compiled::Model model;
  model.bones = table.bones;
  compiled::SubModel sub;
  for (float x : {-2.0f, 2.0f})
    for (float y : {-3.0f, 3.0f})
      for (float z : {0.0f, 5.0f}) {
        sub.vertices.push_back({x, y, z});
        sub.vertex_bones.push_back(0);
      }
  sub.vertices.push_back({0.5f, 4.0f, 4.0f});
  sub.vertex_bones.push_back(2);
  model.body_parts.push_back({"body", 1, {sub}});
  return model;
}

TEST(Hitboxes, AutomaticFromVerticesAndChildren) {
  Scene scene = linked_scene();
  scene.game.hit_groups.push_back({3, "root"});
  CompileOptions options;
  options.print_hitboxes = true;
  const BoneTable table = build_bone_table(scene, options, nullptr);
  compiled::Model model = geometry(table);
  std::vector<std::string> messages;
  compile_links(scene, table, options, model, &messages);
  ASSERT_EQ(model.hitboxes.size(), 1u); // Neck has nothing, Thin is 0.5 thick in x
  EXPECT_EQ(model.hitboxes[0].bone, 0);
  EXPECT_EQ(model.hitboxes[0].group, 3);
  EXPECT_EQ(model.hitboxes[0].min, glm::vec3(-2, -3, 0));
  EXPECT_EQ(model.hitboxes[0].max, glm::vec3(2, 3, 10)); // grown to the child Neck
  ASSERT_EQ(messages.size(), 1u);
  EXPECT_EQ(messages[0], "$hbox 3 \"Root\" -2.00 -3.00 0.00 2.00 3.00 10.00");
}

TEST(Hitboxes, HitGroupsAreInherited) {
  Scene scene = linked_scene();
  scene.game.hit_groups.push_back({3, "Root"});
  const BoneTable table = build_bone_table(scene, {}, nullptr);
  compiled::Model model = geometry(table);
  model.body_parts[0].models[0].vertices = {{-1, -1, -1}, {1, 1, 1}};
  model.body_parts[0].models[0].vertex_bones = {1, 1};
  compile_links(scene, table, {}, model, nullptr);
  ASSERT_EQ(model.hitboxes.size(), 1u);
  EXPECT_EQ(model.hitboxes[0].bone, 1);
  EXPECT_EQ(model.hitboxes[0].group, 3);
}

TEST(Hitboxes, ExplicitBoxesAsGiven) {
  Scene scene = linked_scene();
  scene.game.hitboxes.push_back({7, "NECK", {-1, -1, -1}, {1, 2, 3}});
  const BoneTable table = build_bone_table(scene, {}, nullptr);
  compiled::Model model = geometry(table);
  compile_links(scene, table, {}, model, nullptr);
  ASSERT_EQ(model.hitboxes.size(), 1u);
  EXPECT_EQ(model.hitboxes[0].bone, 1);
  EXPECT_EQ(model.hitboxes[0].group, 7);
  EXPECT_EQ(model.hitboxes[0].max, glm::vec3(1, 2, 3));
}

TEST(Links, ControllersAndAttachments) {
  Scene scene = linked_scene();
  scene.game.controllers = {
      {0, "neck", kMotionYR, -60, 60}, {1, "Neck", kMotionZR, 0, 360}, {4, "Neck", kMotionY, 0, 5}};
  scene.game.attachments = {{"", "Neck", {0, 3.5f, 0}}, {"", "root", {1, 0, 0}}};
  const BoneTable table = build_bone_table(scene, {}, nullptr);
  compiled::Model model = geometry(table);
  compile_links(scene, table, {}, model, nullptr);
  ASSERT_EQ(model.controllers.size(), 3u);
  EXPECT_EQ(model.controllers[0].type, uint32_t(kMotionYR));
  EXPECT_EQ(model.controllers[1].type, uint32_t(kMotionZR | kMotionRLoop));
  EXPECT_EQ(model.controllers[2].index, 4);
  EXPECT_EQ(model.bones[1].controller, (std::array<int, 6>{-1, 2, -1, -1, 0, 1}));
  ASSERT_EQ(model.attachments.size(), 2u);
  EXPECT_EQ(model.attachments[0].bone, 1);
  EXPECT_EQ(model.attachments[1].bone, 0);
  EXPECT_EQ(model.attachments[0].origin, glm::vec3(0, 3.5f, 0));
}

TEST(Links, UnknownBoneIsAnError) {
  Scene scene = linked_scene();
  scene.game.attachments = {{"", "Hand", {0, 0, 0}}};
  const BoneTable table = build_bone_table(scene, {}, nullptr);
  compiled::Model model = geometry(table);
  try {
    compile_links(scene, table, {}, model, nullptr);
    FAIL() << "expected an error";
  } catch (const Error& error) {
    EXPECT_NE(std::string(error.what()).find("attachment 0 names bone \"Hand\""), std::string::npos)
        << error.what();
  }
}

} // namespace
} // namespace gb::compile

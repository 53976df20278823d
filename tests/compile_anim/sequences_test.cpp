// compile_sequences end to end on small scenes, the transition table (§12) and sequence
// groups (§13).
#include "exporters/mdl/sequence_steps.h"
#include "test_scenes.h"

#include <gtest/gtest.h>

namespace gb::compile {
namespace {

constexpr float kHalfPi = 1.57079632679f;

Scene two_bone_scene() {
  Scene scene;
  scene.bones = {test::make_bone("Root", -1, {1, 2, 3}), test::make_bone("Head", 0, {0, 0, 10})};
  test::add_body(scene, {0, 1});
  scene.game.model_name = "models/man.mdl";
  return scene;
}

compiled::Model compile(const Scene& scene, std::vector<std::string>* messages = nullptr) {
  const BoneTable table = build_bone_table(scene, {}, nullptr);
  compiled::Model model;
  model.bones = table.bones;
  // One vertex per bone at the bone origin stands in for compile_geometry's output.
  compiled::SubModel sub;
  sub.vertices = {{0, 0, 0}, {0, 0, 0}};
  sub.vertex_bones = {0, 1};
  model.body_parts.push_back({"body", 1, {sub}});
  compile_sequences(scene, table, {}, model, messages);
  return model;
}

TEST(Sequences, FrameRangeEventsAndDescriptor) {
  Scene scene = two_bone_scene();
  scene.animations.push_back(test::rest_animation(scene, "idle", 10, 5)); // times 5..14
  Sequence sequence = test::make_sequence("idle", 0);
  sequence.frame_start = 7;
  sequence.frame_end = 11;
  sequence.fps = 12;
  sequence.loop = true;
  sequence.activity = 1;
  sequence.activity_weight = 2;
  sequence.events = {{8, 1004, "step.wav"}, {20, 5001, ""}};
  sequence.blend_axes[0] = {kMotionXR, -45, 45};
  scene.game.sequences.push_back(sequence);
  std::vector<std::string> messages;
  const compiled::Model model = compile(scene, &messages);
  const compiled::Sequence& out = model.sequences[0];
  EXPECT_EQ(out.frame_count, 5);
  EXPECT_EQ(out.fps, 12.0f);
  EXPECT_EQ(out.flags, 1);
  EXPECT_EQ(out.activity, 1);
  EXPECT_EQ(out.activity_weight, 2);
  ASSERT_EQ(out.events.size(), 2u);
  EXPECT_EQ(out.events[0].frame, 1);
  EXPECT_EQ(out.events[0].options, "step.wav");
  EXPECT_EQ(out.events[1].frame, 4); // clamped to the last frame
  ASSERT_EQ(messages.size(), 1u);
  EXPECT_NE(messages[0].find("clamped to 11"), std::string::npos) << messages[0];
  EXPECT_EQ(out.blend_type[0], int32_t(kMotionXR));
  EXPECT_EQ(out.blend_start[0], -45.0f);
  EXPECT_EQ(out.blend_end[0], 45.0f);
  EXPECT_EQ(model.sequence_groups.size(), 1u);
  EXPECT_EQ(model.sequence_groups[0].label, "default");
  EXPECT_EQ(model.transition_nodes, 0);
  EXPECT_FLOAT_EQ(model.bones[0].scale[0], 128.0f / 32767.0f);
}

TEST(Sequences, AbsentRootTakesUnturnedDefault) {
  Scene scene = two_bone_scene();
  Animation animation = test::rest_animation(scene, "idle", 2);
  animation.bone_present[0] = 0;
  scene.animations.push_back(animation);
  scene.game.sequences.push_back(test::make_sequence("idle", 0));
  std::vector<std::string> messages;
  const compiled::Model model = compile(scene, &messages);
  ASSERT_EQ(messages.size(), 1u);
  EXPECT_NE(messages[0].find("does not animate \"Root\""), std::string::npos) << messages[0];
  for (const std::vector<uint16_t>& channel : model.sequences[0].blends[0][0].channels)
    EXPECT_TRUE(channel.empty()); // equal to the default: no turn
  // Bounding box: root vertex at (1,2,3), head vertex 10 above it.
  EXPECT_EQ(model.sequences[0].bbmin, glm::vec3(1, 2, 3));
  EXPECT_EQ(model.sequences[0].bbmax, glm::vec3(1, 2, 13));
}

TEST(Sequences, PresentRootIsTurnedInStreamsAndBox) {
  Scene scene = two_bone_scene();
  scene.animations.push_back(test::rest_animation(scene, "idle", 1));
  scene.game.sequences.push_back(test::make_sequence("idle", 0));
  const compiled::Model model = compile(scene);
  const compiled::BoneAnimation& root = model.sequences[0].blends[0][0];
  EXPECT_FALSE(root.channels[0].empty());
  EXPECT_FALSE(root.channels[5].empty());
  EXPECT_NEAR(model.sequences[0].bbmin.x, -2.0f, 1e-5f); // (1,2) turned to (-2,1)
  EXPECT_NEAR(model.sequences[0].bbmin.y, 1.0f, 1e-5f);
  // rz delta pi/2 needs a wider range than pi/8: scale = (pi/2)/32767
  EXPECT_NEAR(model.bones[0].scale[5], kHalfPi / 32767.0f, 1e-9f);
}

TEST(Sequences, BlendsAreEncodedPerBlend) {
  Scene scene = two_bone_scene();
  scene.animations.push_back(test::rest_animation(scene, "a", 3));
  scene.animations.push_back(test::rest_animation(scene, "b", 3));
  Sequence sequence = test::make_sequence("aim", 0);
  sequence.blends.push_back(1);
  scene.game.sequences.push_back(sequence);
  const compiled::Model model = compile(scene);
  ASSERT_EQ(model.sequences[0].blends.size(), 2u);
  EXPECT_EQ(model.sequences[0].blends[1].size(), 2u);
}

compiled::Sequence node_sequence(int entry, int exit, bool reversible = false) {
  compiled::Sequence sequence;
  sequence.entry_node = entry;
  sequence.exit_node = exit;
  sequence.node_flags = reversible ? 1 : 0;
  return sequence;
}

TEST(Transitions, ChainMatchesValveCompiledTable) {
  // assimp sequence_transitions.qc: node 1..4, transition 1 2, 2 3, 3 4.
  compiled::Model model;
  for (int n = 1; n <= 4; ++n) model.sequences.push_back(node_sequence(n, n));
  model.sequences.push_back(node_sequence(1, 2));
  model.sequences.push_back(node_sequence(2, 3));
  model.sequences.push_back(node_sequence(3, 4));
  build_transition_table(model);
  EXPECT_EQ(model.transition_nodes, 4);
  EXPECT_EQ(model.transitions,
            (std::vector<uint8_t>{0, 2, 2, 2, 0, 0, 3, 3, 0, 0, 0, 4, 0, 0, 0, 0}));
}

TEST(Transitions, ReversibleAndExitOnlyNodes) {
  compiled::Model model;
  model.sequences.push_back(node_sequence(2, 2));
  model.sequences.push_back(node_sequence(1, 2, true));
  model.sequences.push_back(node_sequence(2, 3)); // node 3 is exit-only: dropped (Valve)
  build_transition_table(model);
  EXPECT_EQ(model.transition_nodes, 2);
  // 2 -> 2 stays empty although 2 -> 1 -> 2 exists: Valve never fills a node's route to itself.
  EXPECT_EQ(model.transitions, (std::vector<uint8_t>{0, 2, 1, 0}));
}

TEST(Transitions, TwelveNodesWithMultiStepRoutesGiveValvesTable) {
  // 12 nodes (each has an idle sequence), a ring with shortcuts and two reversible links.
  compiled::Model model;
  for (int n = 1; n <= 12; ++n) model.sequences.push_back(node_sequence(n, n));
  const int links[][3] = {{1, 2, 0},   {2, 3, 0},  {3, 4, 0}, {4, 5, 0}, {5, 6, 0},
                          {6, 12, 0},  {12, 7, 0}, {7, 8, 1}, {8, 9, 0}, {9, 10, 0},
                          {10, 11, 0}, {11, 1, 0}, {1, 9, 0}, {3, 10, 1}};
  for (const auto& link : links)
    model.sequences.push_back(node_sequence(link[0], link[1], link[2] != 0));
  build_transition_table(model);
  ASSERT_EQ(model.transition_nodes, 12);
  // Worked out from Valve's rules (issue #17 §5) by an independent model of them. What each
  // rule decides here:
  //  - 1 -> 10 is 9 (1 -> 9 -> 10, found in pass 1), not 2: 1 -> 3 is found in the same
  //    pass but only counts from the next one;
  //  - 6 -> 7 and 1 -> 7 stay empty: their only way is through node 12, the last node,
  //    which is never an intermediate step;
  //  - the diagonal stays empty although every node of the ring reaches itself;
  //  - 8 -> 12 is a seven-step route (8 9 10 3 4 5 6 12), found over several passes.
  const std::vector<uint8_t> valve = {
      0,  2,  2,  2,  2,  2,  0, 0, 9,  9,  2,  2,  //
      3,  0,  3,  3,  3,  3,  0, 0, 3,  3,  3,  3,  //
      10, 10, 0,  4,  4,  4,  0, 0, 10, 10, 10, 4,  //
      0,  0,  0,  0,  5,  5,  0, 0, 0,  0,  0,  5,  //
      0,  0,  0,  0,  0,  6,  0, 0, 0,  0,  0,  6,  //
      0,  0,  0,  0,  0,  0,  0, 0, 0,  0,  0,  12, //
      8,  8,  8,  8,  8,  8,  0, 8, 8,  8,  8,  8,  //
      9,  9,  9,  9,  9,  9,  7, 0, 9,  9,  9,  9,  //
      10, 10, 10, 10, 10, 10, 0, 0, 0,  10, 10, 10, //
      11, 11, 3,  3,  3,  3,  0, 0, 11, 0,  11, 3,  //
      1,  1,  1,  1,  1,  1,  0, 0, 1,  1,  0,  1,  //
      7,  7,  7,  7,  7,  7,  7, 7, 7,  7,  7,  0,  //
  };
  EXPECT_EQ(model.transitions, valve);
}

TEST(Transitions, NoNodesNoTable) {
  compiled::Model model;
  model.sequences.push_back(node_sequence(0, 0));
  build_transition_table(model);
  EXPECT_EQ(model.transition_nodes, 0);
  EXPECT_TRUE(model.transitions.empty());
}

// A compiled sequence whose animation counts `bytes` (12 per bone entry + 2 per item).
compiled::Sequence sized_sequence(size_t bytes, int activity = 0) {
  compiled::Sequence sequence;
  sequence.activity = activity;
  compiled::BoneAnimation bone;
  bone.channels[0].assign((bytes - 12) / 2, 0);
  sequence.blends = {{bone}};
  return sequence;
}

TEST(SequenceGroups, AutomaticGroupsRespectTheLimit) {
  Scene scene;
  scene.game.model_name = "../../compiled_models/man.mdl";
  scene.game.sequence_group_size_kib = 1;
  compiled::Model model;
  model.sequences = {sized_sequence(600, 1), sized_sequence(600), sized_sequence(600),
                     sized_sequence(300), sized_sequence(200)};
  EXPECT_EQ(sequence_animation_bytes(model.sequences[1]), 600u);
  assign_sequence_groups(scene, model, nullptr);
  EXPECT_EQ(model.sequences[0].group, 0); // activity: stays in the main file
  EXPECT_EQ(model.sequences[1].group, 1);
  EXPECT_EQ(model.sequences[2].group, 2); // 600 + 600 > 1024
  EXPECT_EQ(model.sequences[3].group, 2); // 900 fits
  EXPECT_EQ(model.sequences[4].group, 3); // 1100 does not
  ASSERT_EQ(model.sequence_groups.size(), 4u);
  EXPECT_EQ(model.sequence_groups[0].label, "default");
  EXPECT_EQ(model.sequence_groups[0].name, "");
  EXPECT_EQ(model.sequence_groups[1].label, "");
  EXPECT_EQ(model.sequence_groups[1].name, "models\\man01.mdl");
  EXPECT_EQ(model.sequence_groups[3].name, "models\\man03.mdl");
}

TEST(SequenceGroups, GroupOneExistsEvenWhenEmpty) {
  Scene scene;
  scene.game.model_name = "man.mdl";
  scene.game.sequence_group_size_kib = 64;
  compiled::Model model;
  model.sequences = {sized_sequence(100, 1), sized_sequence(100, 3)};
  assign_sequence_groups(scene, model, nullptr);
  ASSERT_EQ(model.sequence_groups.size(), 2u); // as the corpus man01.mdl
  EXPECT_EQ(model.sequences[1].group, 0);
}

TEST(SequenceGroups, ExplicitLabels) {
  Scene scene;
  scene.game.model_name = "models\\dup.mdl";
  scene.game.sequence_groups = {{"default"}, {"walks"}};
  scene.game.sequence_group_size_kib = 64; // ignored with explicit groups
  scene.game.sequences.resize(2);
  scene.game.sequences[1].group = 1;
  compiled::Model model;
  model.sequences = {sized_sequence(100), sized_sequence(100)};
  std::vector<std::string> messages;
  assign_sequence_groups(scene, model, &messages);
  ASSERT_EQ(model.sequence_groups.size(), 2u);
  EXPECT_EQ(model.sequence_groups[1].label, "walks");
  EXPECT_EQ(model.sequence_groups[1].name, "models\\dup01.mdl");
  EXPECT_EQ(model.sequences[0].group, 0);
  EXPECT_EQ(model.sequences[1].group, 1);
  EXPECT_EQ(messages.size(), 1u);
}

} // namespace
} // namespace gb::compile

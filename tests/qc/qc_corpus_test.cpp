// Every QC of the corpus loads; exact counts for three models were taken by hand from the
// QC and SMD files (grep for $sequence/event/$hbox lines, nodes blocks united by name,
// texture names of the triangles blocks), not from this reader.
#include "importers/qc/qc_reader.h"
#include "tests/support/test_support.h"

#include <gtest/gtest.h>

namespace fs = std::filesystem;

namespace {

std::vector<fs::path> corpus_qcs(const fs::path& corpus) {
  std::vector<fs::path> qcs;
  for (const auto& entry : fs::recursive_directory_iterator(corpus / "hl-sources"))
    if (entry.path().extension() == ".qc") qcs.push_back(entry.path());
  std::sort(qcs.begin(), qcs.end());
  return qcs;
}

size_t count_events(const gb::Scene& scene) {
  size_t n = 0;
  for (const auto& seq : scene.game.sequences) n += seq.events.size();
  return n;
}

size_t count_blends(const gb::Scene& scene) {
  size_t n = 0;
  for (const auto& seq : scene.game.sequences) n += seq.blends.size();
  return n;
}

size_t count_models(const gb::Scene& scene) {
  size_t n = 0;
  for (const auto& part : scene.game.body_parts) n += part.models.size();
  return n;
}

TEST(QcCorpus, EveryQcLoads) {
  GB_REQUIRE_CORPUS(corpus);
  const auto qcs = corpus_qcs(corpus);
  EXPECT_EQ(qcs.size(), 15u);
  for (const auto& qc : qcs) {
    SCOPED_TRACE(qc.string());
    gb::Scene scene;
    ASSERT_NO_THROW(scene = gb::read_qc(qc));
    EXPECT_FALSE(scene.game.sequences.empty());
    EXPECT_FALSE(scene.meshes.empty());
    for (const auto& material : scene.materials) EXPECT_GE(material.image, 0) << material.name;
  }
}

TEST(QcCorpus, StrooperCounts) {
  GB_REQUIRE_CORPUS(corpus);
  gb::Scene s = gb::read_qc(corpus / "hl-sources/strooper/models/strooper/strooper.qc");
  EXPECT_EQ(s.bones.size(), 72u);
  EXPECT_EQ(s.game.sequences.size(), 34u);
  EXPECT_EQ(count_events(s), 29u);
  EXPECT_EQ(count_blends(s), 36u); // two sequences blend two SMDs
  EXPECT_EQ(s.animations.size(), 36u);
  EXPECT_EQ(s.game.body_parts.size(), 2u);
  EXPECT_EQ(count_models(s), 3u);
  EXPECT_EQ(s.game.body_parts[1].models[0].mesh, -1); // "blank" first in "weapons"
  EXPECT_EQ(s.game.controllers.size(), 1u);
  EXPECT_EQ(s.game.attachments.size(), 3u);
  EXPECT_EQ(s.game.hitboxes.size(), 29u);
  ASSERT_EQ(s.game.texture_groups.size(), 1u);
  EXPECT_EQ(s.game.texture_groups[0].families.size(), 4u);
  // shock_trooper, eye_01, shock_rifle from the SMDs, then eye_02, eye_03 from the group.
  ASSERT_EQ(s.materials.size(), 5u);
  EXPECT_EQ(s.materials[3].name, "eye_02.bmp");
  EXPECT_EQ(s.images.size(), 5u);
  const gb::Sequence& frontkick = s.game.sequences[13];
  EXPECT_EQ(frontkick.name, "frontkick");
  ASSERT_EQ(frontkick.events.size(), 5u);
  EXPECT_EQ(frontkick.events[0].event, 1012);
  EXPECT_EQ(frontkick.events[0].options, "shocktrooper/shock_trooper_attack.wav");
  EXPECT_EQ(frontkick.activity_name, "ACT_MELEE_ATTACK1");
  EXPECT_EQ(frontkick.activity, 30);
  EXPECT_EQ(s.game.sequences[16].blend_axes[0].type, uint32_t(gb::kMotionXR));
  EXPECT_EQ(s.game.eye_position, glm::vec3(0, 32, 73));
}

TEST(QcCorpus, HeadcrabCounts) {
  GB_REQUIRE_CORPUS(corpus);
  gb::Scene s = gb::read_qc(corpus / "hl-sources/headcrab/models/headcrab/headcrab.qc");
  EXPECT_EQ(s.bones.size(), 29u);
  EXPECT_EQ(s.game.sequences.size(), 23u);
  EXPECT_EQ(count_events(s), 10u);
  EXPECT_EQ(s.animations.size(), 23u);
  EXPECT_EQ(s.game.hitboxes.size(), 13u);
  ASSERT_EQ(s.materials.size(), 5u);
  EXPECT_EQ(s.materials[4].name, "transparent section.bmp");
  const gb::Sequence& crabbed = s.game.sequences[14]; // multi-line event block
  EXPECT_EQ(crabbed.name, "headcrabbed#1");
  ASSERT_EQ(crabbed.events.size(), 3u);
  EXPECT_EQ(crabbed.events[1].event, 1003);
  EXPECT_EQ(crabbed.events[1].frame, 110);
  EXPECT_EQ(crabbed.events[1].options, "splat");
  EXPECT_EQ(s.game.sequences[0].activity_weight, 15);
  EXPECT_EQ(s.game.bbox_max, glm::vec3(12, 12, 24));
}

TEST(QcCorpus, ManCounts) {
  GB_REQUIRE_CORPUS(corpus);
  gb::Scene s = gb::read_qc(corpus / "hl-sources/assimp_man/models/man/man.qc");
  EXPECT_EQ(s.bones.size(), 9u);
  EXPECT_EQ(s.bones[0].name, "blender_implicit");
  EXPECT_EQ(s.game.sequences.size(), 3u);
  EXPECT_EQ(count_events(s), 2u);
  EXPECT_EQ(count_blends(s), 6u);
  EXPECT_EQ(s.game.sequences[2].blends.size(), 4u);
  // `blend XR -25 25 ... blend YR -30 30`: studiomdl keeps the last one in axis 0 (the
  // Valve-compiled mdl/assimp-hl1/man.mdl stores blendtype {YR, 0}, start -30, end 30).
  EXPECT_EQ(s.game.sequences[2].blend_axes[0].type, uint32_t(gb::kMotionYR));
  EXPECT_EQ(s.game.sequences[2].blend_axes[0].start, -30.0f);
  EXPECT_EQ(s.game.sequences[2].blend_axes[1].type, 0u);
  EXPECT_EQ(s.game.body_parts.size(), 2u);
  EXPECT_EQ(count_models(s), 4u);
  EXPECT_EQ(s.meshes.size(), 4u);
  ASSERT_EQ(s.game.controllers.size(), 3u);
  EXPECT_EQ(s.game.controllers[2].type, uint32_t(gb::kMotionY));
  EXPECT_EQ(s.game.attachments.size(), 2u);
  EXPECT_EQ(s.game.hitboxes.size(), 6u);
  ASSERT_EQ(s.game.texture_groups.size(), 1u);
  EXPECT_EQ(s.game.texture_groups[0].families.size(), 2u);
  EXPECT_EQ(s.game.texture_groups[0].families[0].size(), 2u);
  EXPECT_EQ(s.materials.size(), 5u);
  EXPECT_TRUE(s.game.external_textures);
  EXPECT_EQ(s.game.sequence_group_size_kib, 64);
  EXPECT_EQ(s.game.model_name, "../../compiled_models/man.mdl");
}

TEST(QcCorpus, IncludesCdTexturesAndCaseInsensitiveLookup) {
  GB_REQUIRE_CORPUS(corpus);
  // Ten nested includes; SMD names with parentheses.
  gb::Scene sci =
      gb::read_qc(corpus / "hl-sources/scientist_cower_ld/models/scientist/scientist_cower_ld.qc");
  EXPECT_EQ(sci.game.body_parts.size(), 4u);
  EXPECT_EQ(count_models(sci), 10u); // 1 + 4 heads + 2 needle + 3 items
  EXPECT_EQ(sci.game.controllers.size(), 3u);
  EXPECT_EQ(sci.game.controllers[2].channel, 4);
  // SMDs write NAME.BMP for files called name.bmp.
  gb::Scene gun =
      gb::read_qc(corpus / "hl-sources/v_shotgun_guard_ld/models/v_shotgun/v_shotgun_guard_ld.qc");
  EXPECT_EQ(gun.materials.size(), 10u);
  EXPECT_EQ(gun.images.size(), 10u);
  // Two $cdtexture folders, 9 sequences on one SMD loaded once, groups created per command.
  gb::Scene groups = gb::read_qc(corpus / "hl-sources/assimp_duplicate_sequence_groups/models/"
                                          "duplicate_sequence_groups/duplicate_sequence_groups.qc");
  EXPECT_EQ(groups.animations.size(), 1u);
  EXPECT_EQ(groups.game.sequence_groups.size(), 10u);
  EXPECT_EQ(groups.game.sequences[8].group, 9);
  EXPECT_EQ(groups.game.sequence_groups[4].label, "SequenceGroup");
}

} // namespace

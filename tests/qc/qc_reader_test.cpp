// QC commands into the scene, on small QCs held in memory.
#include "core/error.h"
#include "importers/qc/qc_reader.h"

#include <gtest/gtest.h>

namespace {

const char* kReference = R"(version 1
nodes
0 "root" -1
1 "arm" 0
end
skeleton
time 0
0 0 0 0 0 0 0
1 1 2 3 0 0 0
end
triangles
Skin.bmp
1 0 0 0 0 0 1 0 0
1 1 0 0 0 0 1 1 0
1 0 1 0 0 0 1 0 1
end
)";

const char* kSecondReference = R"(version 1
nodes
0 "root" -1
1 "hand" 0
end
skeleton
time 0
0 5 0 0 0 0 0
1 0 0 1 0 0 0
end
triangles
other.bmp
1 0 0 0 0 0 1 0 0
1 1 0 0 0 0 1 1 0
1 0 1 0 0 0 1 0 1
end
)";

const char* kAnimation = R"(version 1
nodes
0 "root" -1
1 "arm" 0
2 "extra" 0
end
skeleton
time 3
0 0 0 0 0 0 0
1 1 2 3 0 0 0
2 0 0 0 0 0 0
time 4
0 1 0 0 0 0 0
1 1 2 3 0 0 0
2 0 0 0 0 0 0
end
)";

gb::Scene read(gb::MemoryFileSource& files, const std::string& qc) {
  files.add("m/model.qc", qc);
  gb::QcReadOptions options;
  options.files = &files;
  options.load_textures = false;
  return gb::read_qc("m/model.qc", options);
}

gb::MemoryFileSource with_smds() {
  gb::MemoryFileSource files;
  files.add("m/src/ref.smd", kReference);
  files.add("m/src/ref2.smd", kSecondReference);
  files.add("m/src/walk.smd", kAnimation);
  return files;
}

TEST(QcReader, SequenceOptionsOnOneLineAndInBlocks) {
  auto files = with_smds();
  gb::Scene scene = read(files, R"($cd "src"
$body "body" "ref"
$origin 1 2 3 45
$scale 2
$sequence "walk" "walk" LX fps 24 loop ACT_walk 3 frame 3 4 { event 1004 3 "step.wav" } node 2
$sequence idle {
  "walk.smd"
  rotate 10 scale 0.5 origin 4 5 6
  blend XR -45 45
  rtransition 1 2
  { event 5 4 }
  pivot 0 3 4
}
)");
  ASSERT_EQ(scene.game.sequences.size(), 2u);
  const gb::Sequence& walk = scene.game.sequences[0];
  EXPECT_EQ(walk.fps, 24.0f);
  EXPECT_TRUE(walk.loop);
  EXPECT_EQ(walk.motion, uint32_t(gb::kMotionLX));
  EXPECT_EQ(walk.activity, 3);
  EXPECT_EQ(walk.activity_name, "ACT_WALK");
  EXPECT_EQ(walk.activity_weight, 3);
  EXPECT_EQ(walk.frame_start, 3);
  EXPECT_EQ(walk.frame_end, 4);
  ASSERT_EQ(walk.events.size(), 1u);
  EXPECT_EQ(walk.events[0].event, 1004);
  EXPECT_EQ(walk.events[0].options, "step.wav");
  EXPECT_EQ(walk.entry_node, 2);
  EXPECT_EQ(walk.origin, glm::vec3(1, 2, 3));
  EXPECT_EQ(walk.rotate_degrees, 45.0f);
  EXPECT_EQ(walk.scale, 2.0f);
  const gb::Sequence& idle = scene.game.sequences[1];
  // "walk.smd" is the same file: loaded once.
  ASSERT_EQ(scene.animations.size(), 1u);
  EXPECT_EQ(idle.blends, std::vector<int>{0});
  EXPECT_EQ(idle.rotate_degrees, 10.0f);
  EXPECT_EQ(idle.scale, 0.5f);
  EXPECT_EQ(idle.origin, glm::vec3(4, 5, 6));
  EXPECT_EQ(idle.blend_axes[0].type, uint32_t(gb::kMotionXR));
  EXPECT_EQ(idle.blend_axes[0].start, -45.0f);
  EXPECT_TRUE(idle.reversible);
  EXPECT_EQ(idle.exit_node, 2);
  ASSERT_EQ(idle.events.size(), 1u);
  EXPECT_EQ(idle.events[0].options, "");
  ASSERT_EQ(idle.pivots.size(), 1u);
  EXPECT_EQ(idle.pivots[0].end, 4);
}

TEST(QcReader, BraceOnTheNextLineIsTheSequenceBlock) {
  auto files = with_smds();
  gb::Scene scene = read(files, "$cd src\n$body b ref\n$sequence s walk\n{\n fps 12\n loop\n}\n");
  ASSERT_EQ(scene.game.sequences.size(), 1u);
  EXPECT_EQ(scene.game.sequences[0].fps, 12.0f);
  EXPECT_TRUE(scene.game.sequences[0].loop);
}

TEST(QcReader, SingleLineEventDoesNotSwallowTheNextOption) {
  auto files = with_smds();
  gb::Scene scene =
      read(files, "$cd src\n$body b ref\n$sequence s walk event 5 10 fps 20 event 6 11 \"x\"\n");
  const gb::Sequence& seq = scene.game.sequences.at(0);
  ASSERT_EQ(seq.events.size(), 2u);
  EXPECT_EQ(seq.events[0].options, "");
  EXPECT_EQ(seq.fps, 20.0f);
  EXPECT_EQ(seq.events[1].options, "x");
}

TEST(QcReader, TexturesWithoutCdtextureComeFromTheCdFolderThenTheSmdFolder) {
  auto files = with_smds();
  files.add(
      "m/meshes/ref3.smd",
      std::string(kReference).replace(std::string(kReference).find("Skin.bmp"), 8, "near.bmp"));
  files.add("m/src/SKIN.BMP", "not a bmp");
  files.add("m/meshes/near.bmp", "not a bmp either");
  files.add("m/model.qc", "$cd src\n$body a ref\n$body b ../meshes/ref3\n");
  gb::QcReadOptions options;
  options.files = &files;
  try {
    gb::read_qc("m/model.qc", options);
    FAIL();
  } catch (const gb::Error& e) {
    // Found (case ignored) in the $cd folder, so the BMP reader is what fails, on that file.
    EXPECT_NE(e.where().file.find("SKIN.BMP"), std::string::npos) << e.what();
  }
  files.add("m/src/SKIN.BMP", "");
  files.add("m/model.qc", "$cd src\n$body b ../meshes/ref3\n");
  try {
    gb::read_qc("m/model.qc", options);
    FAIL();
  } catch (const gb::Error& e) {
    EXPECT_NE(e.where().file.find("meshes/near.bmp"), std::string::npos) << e.what();
  }
}

TEST(QcReader, BonesMergeByNameAndAnimationsMapToThem) {
  auto files = with_smds();
  gb::Scene scene = read(files, "$cd src\n$body a ref\n$body b ref2\n$sequence s walk\n");
  ASSERT_EQ(scene.bones.size(), 3u); // root, arm, hand
  EXPECT_EQ(scene.bones[2].name, "hand");
  EXPECT_EQ(scene.bones[2].parent, 0);
  // root's rest comes from the first SMD that has it; ref2's own pose is its bind pose.
  EXPECT_EQ(scene.bones[0].rest.position, glm::vec3(0, 0, 0));
  ASSERT_EQ(scene.meshes.size(), 2u);
  EXPECT_EQ(scene.meshes[1].bind_pose[0].position, glm::vec3(5, 0, 0));
  EXPECT_EQ(scene.meshes[1].bind_pose[1].position, glm::vec3(1, 2, 3)); // not in ref2: rest
  EXPECT_EQ(scene.meshes[1].triangles[0].corners[0].bone, 2);
  ASSERT_EQ(scene.materials.size(), 2u);
  EXPECT_EQ(scene.materials[0].name, "Skin.bmp");
  const gb::Animation& walk = scene.animations[0];
  EXPECT_EQ(walk.bone_count, 3);
  EXPECT_EQ(walk.frame_count(), 2);
  EXPECT_EQ(walk.first_frame, 3);
  EXPECT_EQ(walk.bone_present, (std::vector<uint8_t>{1, 1, 0}));
  EXPECT_EQ(walk.pose(1, 0).position, glm::vec3(1, 0, 0));
  // "extra" exists only in the animation: dropped with a warning.
  bool warned = false;
  for (const auto& w : scene.warnings) warned |= w.find("'extra'") != std::string::npos;
  EXPECT_TRUE(warned);
}

TEST(QcReader, ParentMismatchIsAnError) {
  gb::MemoryFileSource files = with_smds();
  files.add("m/src/bad.smd",
            "version 1\nnodes\n0 \"arm\" -1\nend\nskeleton\ntime 0\n0 0 0 0 0 0 0\nend\n");
  try {
    read(files, "$cd src\n$body a ref\n\n$body b bad\n");
    FAIL();
  } catch (const gb::Error& e) {
    EXPECT_EQ(e.where().file, "m/model.qc");
    EXPECT_EQ(e.where().line, 4);
    EXPECT_NE(std::string(e.what()).find("illegal parent bone replacement"), std::string::npos);
  }
}

TEST(QcReader, BodygroupsControllersLinksAndTextures) {
  auto files = with_smds();
  gb::Scene scene = read(files, R"($cd src
$texrendermode "glass.bmp" additive
$bodygroup heads { studio "ref" reverse scale 2
blank studio ref2 }
$texrendermode skin.bmp masked
$texrendermode skin.bmp fullbright
$texrendermode skin.bmp sparkly
$texturegroup skins { { "skin.bmp" } { "skin2.bmp" } }
$controller mouth "arm" ZR 0 30
$controller 1 "arm" YR -180 180
$controller 2 arm Q 0 1
$attachment 0 "arm" 1 2 3 extra
$hbox 3 "arm" -1 -2 -3 1 2 3
$hgroup 2 root
$mirrorbone arm
$renamebone arm limb
$flags 768
$gamma 2.2
$externaltextures
$sequencegroup "more"
$sequence s walk
)");
  ASSERT_EQ(scene.game.body_parts.size(), 1u);
  const auto& models = scene.game.body_parts[0].models;
  ASSERT_EQ(models.size(), 3u);
  EXPECT_TRUE(models[0].reverse);
  EXPECT_EQ(models[0].scale, 2.0f);
  EXPECT_EQ(models[1].mesh, -1);
  EXPECT_EQ(models[1].name, "blank");
  // Order of first reference: glass ($texrendermode before the bodies), Skin, other, skin2.
  ASSERT_EQ(scene.materials.size(), 4u);
  EXPECT_EQ(scene.materials[0].name, "glass.bmp");
  EXPECT_EQ(scene.materials[0].flags, uint32_t(gb::kAdditive));
  EXPECT_EQ(scene.materials[1].flags, uint32_t(gb::kMasked | gb::kFullbright));
  EXPECT_EQ(scene.materials[3].name, "skin2.bmp");
  ASSERT_EQ(scene.game.texture_groups.size(), 1u);
  EXPECT_EQ(scene.game.texture_groups[0].families, (std::vector<std::vector<int>>{{1}, {3}}));
  ASSERT_EQ(scene.game.controllers.size(), 2u); // "Q" is not a motion name: dropped
  EXPECT_EQ(scene.game.controllers[0].channel, 4);
  EXPECT_EQ(scene.game.controllers[0].type, uint32_t(gb::kMotionZR));
  EXPECT_EQ(scene.game.controllers[1].type, uint32_t(gb::kMotionYR | gb::kMotionRLoop));
  ASSERT_EQ(scene.game.attachments.size(), 1u);
  EXPECT_EQ(scene.game.attachments[0].origin, glm::vec3(1, 2, 3));
  ASSERT_EQ(scene.game.hitboxes.size(), 1u);
  EXPECT_EQ(scene.game.hitboxes[0].max, glm::vec3(1, 2, 3));
  EXPECT_EQ(scene.game.hit_groups[0].bone, "root");
  EXPECT_EQ(scene.game.mirror_bones, std::vector<std::string>{"arm"});
  EXPECT_EQ(scene.game.renamed_bones[0].to, "limb");
  EXPECT_EQ(scene.game.flags, 768);
  EXPECT_EQ(scene.game.gamma, 2.2f);
  EXPECT_TRUE(scene.game.external_textures);
  ASSERT_EQ(scene.game.sequence_groups.size(), 2u);
  EXPECT_EQ(scene.game.sequences[0].group, 1);
  int sparkly = 0;
  for (const auto& w : scene.warnings) sparkly += w.find("m/model.qc:7") == 0;
  EXPECT_EQ(sparkly, 1);
}

TEST(QcReader, UnknownCommandIsAWarningWithFileAndLine) {
  auto files = with_smds();
  gb::Scene scene =
      read(files, "$cd src\n$body a ref\n\n$keepallbones\nnot a command\n$sequence s walk\n");
  int unknown = 0;
  for (const auto& w : scene.warnings)
    unknown += w == "m/model.qc:4: unknown command $keepallbones";
  EXPECT_EQ(unknown, 1);
  EXPECT_EQ(scene.game.sequences.size(), 1u);
}

TEST(QcReader, MissingSmdNamesQcLineAndPathTried) {
  auto files = with_smds();
  try {
    read(files, "$cd src\n$body a ref\n$sequence s \"nowhere\"\n");
    FAIL();
  } catch (const gb::Error& e) {
    EXPECT_EQ(e.where().file, "m/model.qc");
    EXPECT_EQ(e.where().line, 3);
    EXPECT_NE(std::string(e.what()).find("m/src/nowhere.smd"), std::string::npos) << e.what();
  }
}

TEST(QcReader, MissingTextureNamesQcLineSmdAndTexture) {
  auto files = with_smds();
  files.add("m/model.qc", "$cd src\n$cdtexture tex\n\n$body a ref\n");
  gb::QcReadOptions options;
  options.files = &files;
  try {
    gb::read_qc("m/model.qc", options);
    FAIL();
  } catch (const gb::Error& e) {
    EXPECT_EQ(e.where().line, 4);
    std::string what = e.what();
    EXPECT_NE(what.find("Skin.bmp"), std::string::npos) << what;
    EXPECT_NE(what.find("ref.smd"), std::string::npos) << what;
  }
}

TEST(QcReader, SequenceWithoutAnimationIsAnError) {
  auto files = with_smds();
  EXPECT_THROW(read(files, "$cd src\n$body a ref\n$sequence s fps 30\n"), gb::Error);
}

TEST(QcReader, IncompleteLineNamesFileAndLine) {
  auto files = with_smds();
  try {
    read(files, "$cd src\n$body a ref\n$hbox 1 \"arm\" 1 2\n");
    FAIL();
  } catch (const gb::Error& e) {
    EXPECT_EQ(e.where().line, 3);
  }
}

} // namespace

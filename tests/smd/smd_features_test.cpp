// What real SMDs hold beyond the SDK appendix: CRLF, tabs, blank lines, no final newline,
// several roots, Source-style weight links, and animation time blocks with holes.
#include "tests/smd/smd_test_helpers.h"

#include <gtest/gtest.h>

namespace gb {
namespace {

using test::count_warnings;

const char* const kTriangle = "version 1\n"
                              "nodes\n"
                              "0 \"root bone\" -1\n"
                              "1 \"child\" 0\n"
                              "2 \"second root\" -1\n"
                              "end\n"
                              "skeleton\n"
                              "time 0\n"
                              "0 1 2 3 0.1 0.2 0.3\n"
                              "1 4 5 6 0 0 0\n"
                              "2 -7 8.5 -9.25 0 0 1.5\n"
                              "end\n"
                              "triangles\n"
                              "skin.bmp\n"
                              "0 0 0 0 0 0 1 0 0\n"
                              "1 1 0 0 0 0 1 1 0\n"
                              "2 1 1 0 0 0 1 1 1\n"
                              "end\n";

std::string replace_all(std::string text, const std::string& from, const std::string& to) {
  for (size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size()))
    text.replace(at, from.size(), to);
  return text;
}

TEST(SmdFeatures, PlainReferenceFile) {
  Scene scene = parse_smd(kTriangle, "models/t.smd");
  ASSERT_EQ(scene.bones.size(), 3u);
  EXPECT_EQ(scene.bones[0], (Bone{"root bone", -1, {{1, 2, 3}, {0.1f, 0.2f, 0.3f}}, false}));
  EXPECT_EQ(scene.bones[1].parent, 0);
  EXPECT_EQ(scene.bones[2].parent, -1);
  EXPECT_EQ(scene.bones[2].rest.position, glm::vec3(-7.0f, 8.5f, -9.25f));
  ASSERT_EQ(scene.meshes.size(), 1u);
  EXPECT_EQ(scene.meshes[0].name, "t");
  ASSERT_EQ(scene.meshes[0].bind_pose.size(), 3u);
  EXPECT_EQ(scene.meshes[0].bind_pose[2], scene.bones[2].rest);
  const Triangle& triangle = scene.meshes[0].triangles.at(0);
  EXPECT_EQ(triangle.corners[1].bone, 1);
  EXPECT_EQ(triangle.corners[2].bone, 2);
  EXPECT_EQ(triangle.corners[2].uv, glm::vec2(1, 1));
  ASSERT_EQ(scene.animations.size(), 1u);
  EXPECT_EQ(scene.animations[0].name, "t");
  EXPECT_EQ(scene.animations[0].frame_count(), 1);
  EXPECT_EQ(scene.animations[0].pose(0, 2), scene.bones[2].rest);
  EXPECT_TRUE(scene.warnings.empty());
}

TEST(SmdFeatures, CrlfTabsBlankLinesAndNoFinalNewlineReadTheSame) {
  const Scene plain = parse_smd(kTriangle, "t.smd");
  std::string odd = replace_all(kTriangle, "\n", "\r\n");
  odd = replace_all(odd, " 0 ", "\t0 \t");                            // tabs between fields
  odd = replace_all(odd, "\r\n1 ", "\r\n\t  1 ");                     // indented lines
  odd = replace_all(odd, "\r\nskeleton", "\r\n\r\n  \t\r\nskeleton"); // blank lines
  odd = replace_all(odd, "time 0\r\n", "time 0\r\n\r\n// a comment line\r\n");
  odd.resize(odd.size() - 2); // no final newline after the last `end`
  const Scene scene = parse_smd(odd, "t.smd");
  EXPECT_EQ(scene, plain);
  EXPECT_EQ(scene.meshes.at(0).triangles.size(), 1u); // `end\r` is not a texture name
}

TEST(SmdFeatures, KeywordsInAnyCaseAndQuotedTextureLines) {
  std::string text = replace_all(kTriangle, "nodes", "Nodes");
  text = replace_all(text, "skeleton", "Skeleton");
  text = replace_all(text, "time", "Time");
  text = replace_all(text, "triangles", "Triangles");
  text = replace_all(text, "skin.bmp", "\"skin.bmp\"");
  EXPECT_EQ(parse_smd(text, "t.smd"), parse_smd(kTriangle, "t.smd"));
}

TEST(SmdFeatures, MaterialsInOrderOfFirstUseIgnoringCase) {
  const std::string tri = "0 0 0 0 0 0 1 0 0\n0 1 0 0 0 0 1 1 0\n0 1 1 0 0 0 1 1 1\n";
  const std::string text = "version 1\nnodes\n0 \"b\" -1\nend\nskeleton\ntime 0\n0 0 0 0 0 0 0\n"
                           "end\ntriangles\nB.bmp\n" +
                           tri + "transparent section.bmp\n" + tri + "b.BMP\n" + tri +
                           "PLAYER_Helm(Sde1.bmp\n" + tri + "end\n";
  const Scene scene = parse_smd(text, "t.smd");
  ASSERT_EQ(scene.materials.size(), 3u);
  EXPECT_EQ(scene.materials[0].name, "B.bmp");
  EXPECT_EQ(scene.materials[1].name, "transparent section.bmp");
  EXPECT_EQ(scene.materials[2].name, "PLAYER_Helm(Sde1.bmp");
  const auto& triangles = scene.meshes.at(0).triangles;
  ASSERT_EQ(triangles.size(), 4u);
  EXPECT_EQ(triangles[0].material, 0);
  EXPECT_EQ(triangles[1].material, 1);
  EXPECT_EQ(triangles[2].material, 0);
  EXPECT_EQ(triangles[3].material, 2);
}

TEST(SmdFeatures, SourceStyleWeightLinks) {
  std::string text =
      replace_all(kTriangle, "0 0 0 0 0 0 1 0 0\n", "0 0 0 0 0 0 1 0 0 2 1 0.25 2 0.75\n");
  text = replace_all(text, "1 1 0 0 0 0 1 1 0\n", "1 1 0 0 0 0 1 1 0 0\n");
  text = replace_all(text, "2 1 1 0 0 0 1 1 1\n", "2 1 1 0 0 0 1 1 1 1 2 1.000000\n");
  const Scene scene = parse_smd(text, "t.smd");
  const Triangle& triangle = scene.meshes.at(0).triangles.at(0);
  EXPECT_EQ(triangle.corners[0].bone, 0); // the leading field, not the heaviest link
  EXPECT_EQ(triangle.corners[0].weights, (std::vector<BoneWeight>{{1, 0.25f}, {2, 0.75f}}));
  EXPECT_TRUE(triangle.corners[1].weights.empty()); // a link count of 0
  EXPECT_EQ(triangle.corners[2].weights, (std::vector<BoneWeight>{{2, 1.0f}}));
}

const char* const kNodes = "version 1\nnodes\n0 \"a\" -1\n1 \"b\" 0\n2 \"c\" 1\nend\n";

TEST(SmdFeatures, BonesMissingFromATimeBlockAreZeroWithAWarning) {
  const std::string text = std::string(kNodes) + "skeleton\n"
                                                 "time 0\n"        // line 8
                                                 "0 1 1 1 1 1 1\n" //
                                                 "1 2 2 2 2 2 2\n" //
                                                 "2 3 3 3 3 3 3\n" //
                                                 "time 1\n"        // line 12
                                                 "0 4 4 4 0 0 0\n" //
                                                 "end\n";
  const Scene scene = parse_smd(text, "t.smd");
  const Animation& animation = scene.animations.at(0);
  ASSERT_EQ(animation.frame_count(), 2);
  EXPECT_EQ(animation.pose(1, 0).position, glm::vec3(4.0f));
  // Not carried over from frame 0: studiomdl's rule is position 0, rotation 0.
  EXPECT_EQ(animation.pose(1, 1), BonePose{});
  EXPECT_EQ(animation.pose(1, 2), BonePose{});
  EXPECT_EQ(animation.bone_present, (std::vector<uint8_t>{1, 1, 1}));
  EXPECT_EQ(count_warnings(scene, "t.smd:12: ", "2 of 3 bones"), 1)
      << ::testing::PrintToString(scene.warnings);
  EXPECT_EQ(scene.warnings.size(), 1u);
  // The rest pose: the last values seen for each bone.
  EXPECT_EQ(scene.bones[0].rest.position, glm::vec3(4.0f));
  EXPECT_EQ(scene.bones[1].rest.position, glm::vec3(2.0f));
}

TEST(SmdFeatures, MissingBoneWarningsAreCappedWithASummary) {
  std::string text = std::string(kNodes) + "skeleton\n";
  for (int frame = 0; frame < 20; ++frame)
    text += "time " + std::to_string(frame) + "\n0 0 0 0 0 0 0\n1 0 0 0 0 0 0\n";
  text += "end\n";
  const Scene scene = parse_smd(text, "t.smd");
  EXPECT_EQ(scene.animations.at(0).frame_count(), 20);
  ASSERT_EQ(scene.warnings.size(), 9u); // 8 in full, then one line for the other 12
  EXPECT_EQ(count_warnings(scene, "t.smd:8: ", "1 of 3 bones have no pose ('c')"), 1)
      << scene.warnings[0];
  EXPECT_EQ(scene.warnings.back(), "t.smd: 12 more time blocks with bones missing");
}

TEST(SmdFeatures, GapsInTimesAreZeroFramesWithAWarning) {
  const std::string pose = "0 1 1 1 0 0 0\n1 1 1 1 0 0 0\n2 1 1 1 0 0 0\n";
  const std::string text = std::string(kNodes) + "skeleton\ntime 0\n" + pose + // line 8
                           "time 3\n" + pose +                                 // line 12
                           "end\n";
  const Scene scene = parse_smd(text, "t.smd");
  const Animation& animation = scene.animations.at(0);
  ASSERT_EQ(animation.frame_count(), 4);
  EXPECT_EQ(animation.pose(0, 0).position, glm::vec3(1.0f));
  EXPECT_EQ(animation.pose(1, 0), BonePose{});
  EXPECT_EQ(animation.pose(2, 2), BonePose{});
  EXPECT_EQ(animation.pose(3, 2).position, glm::vec3(1.0f));
  EXPECT_EQ(count_warnings(scene, "t.smd:12: ", "times 1..2 missing"), 1)
      << ::testing::PrintToString(scene.warnings);
  EXPECT_EQ(scene.warnings.size(), 1u);
}

TEST(SmdFeatures, NegativeAndUnorderedTimes) {
  const std::string text = std::string(kNodes) +
                           "skeleton\n"
                           "time 0\n0 0 0 0 0 0 0\n1 0 0 0 0 0 0\n2 0 0 0 0 0 0\n"
                           "time -2\n0 -2 0 0 0 0 0\n1 0 0 0 0 0 0\n2 0 0 0 0 0 0\n"
                           "time -1\n0 -1 0 0 0 0 0\n1 0 0 0 0 0 0\n2 0 0 0 0 0 0\n"
                           "end\n";
  const Scene scene = parse_smd(text, "t.smd");
  const Animation& animation = scene.animations.at(0);
  EXPECT_EQ(animation.first_frame, -2);
  ASSERT_EQ(animation.frame_count(), 3);
  EXPECT_EQ(animation.pose(0, 0).position.x, -2.0f);
  EXPECT_EQ(animation.pose(1, 0).position.x, -1.0f);
  EXPECT_EQ(animation.pose(2, 0).position.x, 0.0f);
  EXPECT_TRUE(scene.warnings.empty());
  // Rest pose: the last values in the file (time -1), not those of the highest time.
  EXPECT_EQ(scene.bones[0].rest.position.x, -1.0f);
}

TEST(SmdFeatures, UnknownVertexAnimationBlockIsSkipped) {
  const std::string text = std::string(kTriangle) + "vertexanimation\ntime 0\n0 0 0 0 0 0 0\nend\n";
  const Scene scene = parse_smd(text, "t.smd");
  EXPECT_EQ(scene.meshes.at(0).triangles.size(), 1u);
  EXPECT_EQ(count_warnings(scene, "t.smd:19: ", "vertexanimation"), 1);
}

TEST(SmdFeatures, EmptyTextureNameSkipsTheTriangle) {
  const std::string text = replace_all(kTriangle, "skin.bmp", "\"\"");
  const Scene scene = parse_smd(text, "t.smd");
  EXPECT_TRUE(scene.meshes.empty());
  EXPECT_EQ(count_warnings(scene, "t.smd:14: ", "without a texture"), 1);
}

TEST(SmdFeatures, AnimationFileHasNoMesh) {
  const std::string text = std::string(kNodes) + "skeleton\ntime 5\n0 0 0 0 0 0 0\n1 0 0 0 0 0 "
                                                 "0\n2 0 0 0 0 0 0\nend\n";
  const Scene scene = parse_smd(text, "dir/walk.smd");
  EXPECT_TRUE(scene.meshes.empty());
  EXPECT_TRUE(scene.materials.empty());
  EXPECT_EQ(scene.animations.at(0).name, "walk");
  EXPECT_EQ(scene.animations.at(0).first_frame, 5);
  EXPECT_EQ(scene.animations.at(0).frame_count(), 1);
}

TEST(SmdFeatures, UnquotedAndEmptyBoneNames) {
  std::string text = replace_all(kTriangle, "\"child\"", "child");
  text = replace_all(text, "\"second root\"", "\"\"");
  const Scene scene = parse_smd(text, "t.smd");
  EXPECT_EQ(scene.bones.at(1).name, "child");
  EXPECT_EQ(scene.bones.at(2).name, ""); // studiomdl would end the nodes block here (quirk 9)
  EXPECT_EQ(scene.bones.at(2).parent, -1);
}

TEST(SmdFeatures, RepeatedLinksToOneBone) {
  // More links than bones: allowed, every link is kept as written.
  const std::string text = replace_all(kTriangle, "0 0 0 0 0 0 1 0 0\n",
                                       "0 0 0 0 0 0 1 0 0 4 0 0.25 0 0.25 0 0.25 0 0.25\n");
  const Scene scene = parse_smd(text, "t.smd");
  EXPECT_EQ(scene.meshes.at(0).triangles.at(0).corners[0].weights.size(), 4u);
}

TEST(SmdFeatures, ReadSmdNamesTheMissingFile) {
  try {
    read_smd("/nonexistent/folder/walk.smd");
    ADD_FAILURE() << "no error";
  } catch (const Error& error) {
    EXPECT_NE(std::string(error.what()).find("walk.smd"), std::string::npos) << error.what();
  }
}

} // namespace
} // namespace gb

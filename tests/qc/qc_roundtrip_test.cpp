// read_qc(write_qc_project(scene)) == scene for every corpus QC, and the writer's file naming.
#include "core/error.h"
#include "exporters/qc/qc_writer.h"
#include "importers/qc/qc_reader.h"
#include "tests/support/test_support.h"

#include <gtest/gtest.h>

namespace fs = std::filesystem;

namespace {

void expect_same(const gb::Scene& a, const gb::Scene& b) {
  EXPECT_EQ(a.bones, b.bones);
  EXPECT_EQ(a.meshes.size(), b.meshes.size());
  EXPECT_TRUE(a.meshes == b.meshes);
  EXPECT_TRUE(a.materials == b.materials);
  EXPECT_TRUE(a.images == b.images);
  EXPECT_TRUE(a.animations == b.animations);
  EXPECT_TRUE(a.game.sequences == b.game.sequences);
  EXPECT_TRUE(a.game.body_parts == b.game.body_parts);
  EXPECT_TRUE(a.game == b.game);
  EXPECT_TRUE(a == b);
}

TEST(QcRoundTrip, EveryCorpusQcReadsBackEqual) {
  GB_REQUIRE_CORPUS(corpus);
  std::vector<fs::path> qcs;
  for (const auto& entry : fs::recursive_directory_iterator(corpus / "hl-sources"))
    if (entry.path().extension() == ".qc") qcs.push_back(entry.path());
  std::sort(qcs.begin(), qcs.end());
  ASSERT_FALSE(qcs.empty());
  gb::QcWriteOptions options;
  options.smd.lossless = true;
  options.smd.weight_links = true; // blend_additive's SMD carries Source-style weights
  for (const auto& qc : qcs) {
    SCOPED_TRACE(qc.string());
    const gb::Scene original = gb::read_qc(qc);
    const fs::path out = gb::test::scratch_dir("qc_roundtrip_" + qc.stem().string()) / "out.qc";
    gb::write_qc_project(original, out, options);
    const gb::Scene again = gb::read_qc(out);
    expect_same(original, again);
    // Names with `..` (scientist, duplicate_*) must land inside the project folder.
    for (const char* escaped : {"shared", "shared_anims", "shared_references"})
      EXPECT_FALSE(fs::exists(out.parent_path().parent_path() / escaped)) << escaped;
  }
}

TEST(QcRoundTrip, ClashingAndUnsafeNamesGetTheirOwnFiles) {
  gb::Scene scene;
  scene.bones.push_back(gb::Bone{"root", -1, {}, false});
  for (int i = 0; i < 3; ++i) {
    gb::Mesh mesh;
    mesh.name = "Cube";
    gb::Triangle triangle;
    triangle.material = 0;
    triangle.corners[1].position = glm::vec3(float(i + 1), 0, 0);
    triangle.corners[2].position = glm::vec3(0, 1, 0);
    mesh.triangles.push_back(triangle);
    mesh.bind_pose.resize(1);
    scene.meshes.push_back(mesh);
  }
  gb::Material material;
  material.name = "skin";
  scene.materials.push_back(material);
  gb::BodyPart part;
  part.name = "body";
  const char* names[] = {"Cube", "cube", "C:\\abs\\\"q\".smd"};
  for (int i = 0; i < 3; ++i) part.models.push_back(gb::BodyModel{names[i], i, false, 1.0f});
  scene.game.body_parts.push_back(part);
  gb::Animation anim;
  anim.name = "loop"; // a $sequence keyword
  anim.bone_count = 1;
  anim.bone_present = {1};
  anim.poses.resize(2);
  scene.animations.push_back(anim);
  gb::Sequence seq;
  seq.name = "idle";
  seq.blends = {0};
  scene.game.sequences.push_back(seq);

  const fs::path out = gb::test::scratch_dir("qc_write_names") / "x.qc";
  gb::write_qc_project(scene, out);
  const gb::Scene back = gb::read_qc(out);
  ASSERT_EQ(back.meshes.size(), 3u);
  for (int i = 0; i < 3; ++i)
    EXPECT_EQ(back.meshes[size_t(i)].triangles, scene.meshes[size_t(i)].triangles) << i;
  EXPECT_EQ(back.animations.size(), 1u);
  EXPECT_EQ(back.animations[0].frame_count(), 2);
  EXPECT_EQ(back.game.sequences[0].blends, std::vector<int>{0});
  EXPECT_FALSE(back.game.sequences[0].loop); // "loop" was read as the SMD, not the option
  ASSERT_EQ(back.materials.size(), 1u);
  EXPECT_EQ(back.materials[0].name, "skin.bmp"); // a placeholder BMP was written for it
  EXPECT_GE(back.materials[0].image, 0);
}

TEST(QcRoundTrip, BadIndicesAreAnErrorNotACrash) {
  gb::Scene scene;
  gb::Sequence seq;
  seq.name = "s";
  seq.blends = {3};
  scene.game.sequences.push_back(seq);
  EXPECT_THROW(gb::write_qc_project(scene, gb::test::scratch_dir("qc_bad") / "x.qc"), gb::Error);
}

TEST(QcRoundTrip, YUpSceneIsRefused) {
  gb::Scene scene;
  scene.coordinates.up = gb::UpAxis::Y;
  EXPECT_THROW(gb::write_qc_project(scene, gb::test::scratch_dir("qc_yup") / "x.qc"), gb::Error);
}

} // namespace

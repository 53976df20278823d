// Real SMD files: every one parses, a few have their counts checked against figures taken by
// hand (grep/awk/python on the files), and every one survives write -> parse bit-exactly.
#include "exporters/smd/smd_writer.h"
#include "importers/smd/smd_reader.h"

#include "core/files.h"
#include "core/strings.h"
#include "tests/support/test_support.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <gtest/gtest.h>

namespace gb {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> corpus_smds(const fs::path& corpus) {
  std::vector<fs::path> files;
  for (const auto& entry : fs::recursive_directory_iterator(corpus))
    if (entry.is_regular_file() && to_lower_ascii(entry.path().extension().string()) == ".smd")
      files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  return files;
}

int roots(const Scene& scene) {
  return int(std::count_if(scene.bones.begin(), scene.bones.end(),
                           [](const Bone& bone) { return bone.parent == -1; }));
}

std::vector<std::string> material_names(const Scene& scene) {
  std::vector<std::string> names;
  for (const Material& material : scene.materials) names.push_back(material.name);
  return names;
}

// Every float of the scene's poses and vertices as bits, so -0 vs 0 also counts.
std::vector<uint32_t> float_bits(const Scene& scene) {
  std::vector<uint32_t> bits;
  auto add = [&bits](const float* values, int count) {
    for (int i = 0; i < count; ++i) bits.push_back(std::bit_cast<uint32_t>(values[i]));
  };
  auto add_pose = [&add](const BonePose& pose) {
    add(&pose.position.x, 3);
    add(&pose.rotation.x, 3);
  };
  for (const Bone& bone : scene.bones) add_pose(bone.rest);
  for (const Animation& animation : scene.animations)
    for (const BonePose& pose : animation.poses) add_pose(pose);
  for (const Mesh& mesh : scene.meshes)
    for (const Triangle& triangle : mesh.triangles)
      for (const Vertex& vertex : triangle.corners) {
        add(&vertex.position.x, 3);
        add(&vertex.normal.x, 3);
        add(&vertex.uv.x, 2);
        for (const BoneWeight& weight : vertex.weights) add(&weight.weight, 1);
      }
  return bits;
}

std::string write_back(const Scene& scene, const SmdWriteOptions& options) {
  return scene.meshes.empty() ? write_smd_animation(scene, 0, options)
                              : write_smd_reference(scene, 0, options);
}

TEST(SmdCorpus, EveryCorpusSmdParses) {
  GB_REQUIRE_CORPUS(corpus);
  const std::vector<fs::path> files = corpus_smds(corpus);
  // find ../shared/corpus -iname '*.smd' | wc -l
  EXPECT_EQ(files.size(), 249u);
  for (const fs::path& file : files) {
    SCOPED_TRACE(file.string());
    Scene scene;
    EXPECT_NO_THROW(scene = read_smd(file));
    EXPECT_FALSE(scene.bones.empty());
    EXPECT_EQ(scene.animations.size(), 1u);
    EXPECT_TRUE(scene.warnings.empty()) << scene.warnings.front();
  }
}

TEST(SmdCorpus, TriangleSmdCounts) {
  GB_REQUIRE_CORPUS(corpus);
  // Blank line after `version`, indented lines, no final newline, texture without extension.
  Scene scene = read_smd(corpus / "smd/triangle.smd");
  ASSERT_EQ(scene.bones.size(), 1u);
  EXPECT_EQ(scene.bones[0].name, "TriangleTest0");
  EXPECT_EQ(roots(scene), 1);
  ASSERT_EQ(scene.meshes.size(), 1u);
  EXPECT_EQ(scene.meshes[0].name, "triangle");
  ASSERT_EQ(scene.meshes[0].triangles.size(), 1u);
  EXPECT_EQ(material_names(scene), std::vector<std::string>{"none.quak"});
  EXPECT_EQ(scene.animations[0].frame_count(), 1);
  const Vertex& last = scene.meshes[0].triangles[0].corners[2];
  EXPECT_EQ(last.position, glm::vec3(1.0f, 1.0f, 0.0f));
  EXPECT_EQ(last.uv, glm::vec2(1.0f, 1.0f));
  EXPECT_TRUE(last.weights.empty());
}

TEST(SmdCorpus, HolyGrailCountsAndWeightLinks) {
  GB_REQUIRE_CORPUS(corpus);
  Scene scene = read_smd(corpus / "smd/holy_grailref.smd");
  ASSERT_EQ(scene.bones.size(), 1u);
  EXPECT_EQ(roots(scene), 1);
  ASSERT_EQ(scene.meshes.size(), 1u);
  EXPECT_EQ(scene.meshes[0].triangles.size(), 896u); // grep -c holygrail.tga
  EXPECT_EQ(material_names(scene), std::vector<std::string>{"holygrail.tga"});
  EXPECT_EQ(scene.bones[0].rest.position.z, 6.268408f);
  for (const Triangle& triangle : scene.meshes[0].triangles)
    for (const Vertex& vertex : triangle.corners) {
      ASSERT_EQ(vertex.weights.size(), 1u); // "... 1 0 1.000000" on all 2688 lines
      EXPECT_EQ(vertex.weights[0], (BoneWeight{0, 1.0f}));
    }
  const Vertex& first = scene.meshes[0].triangles[0].corners[0];
  EXPECT_EQ(first.position, glm::vec3(4.642112f, 0.000006f, 0.109110f));
  EXPECT_EQ(first.uv, glm::vec2(0.367188f, 0.382813f));
}

TEST(SmdCorpus, TripmineCountsAndTwoRoots) {
  GB_REQUIRE_CORPUS(corpus);
  Scene scene = read_smd(corpus / "smd/tripmine_boned_world.smd");
  EXPECT_EQ(scene.bones.size(), 46u);
  EXPECT_EQ(roots(scene), 2);
  ASSERT_EQ(scene.meshes.size(), 1u);
  // 41 box + 94 face + 10 lensCHROME + 3 light + 31 side texture lines.
  EXPECT_EQ(scene.meshes[0].triangles.size(), 179u);
  const std::vector<std::string> expected{"side.bmp", "box.bmp", "light.bmp", "face.bmp",
                                          "lensCHROME.bmp"};
  EXPECT_EQ(material_names(scene), expected);
  EXPECT_EQ(scene.meshes[0].bind_pose.size(), 46u);
  EXPECT_EQ(scene.animations[0].frame_count(), 1);
}

TEST(SmdCorpus, HeadcrabReferenceTexturesWithSpaces) {
  GB_REQUIRE_CORPUS(corpus);
  Scene scene = read_smd(corpus / "hl-sources/headcrab/models/headcrab/reference.smd");
  EXPECT_EQ(scene.bones.size(), 29u);
  EXPECT_EQ(scene.bones[1].name, "Bip01 Pelvis");
  EXPECT_EQ(roots(scene), 1);
  ASSERT_EQ(scene.meshes.size(), 1u);
  EXPECT_EQ(scene.meshes[0].triangles.size(), 478u); // 361 + 55 + 26 + 24 + 12
  const std::vector<std::string> expected{"lowerside.bmp", "bottom.bmp", "front.bmp", "butt.bmp",
                                          "transparent section.bmp"};
  EXPECT_EQ(material_names(scene), expected);
}

TEST(SmdCorpus, HeadcrabJumploopAnimation) {
  GB_REQUIRE_CORPUS(corpus);
  Scene scene = read_smd(corpus / "hl-sources/headcrab/models/headcrab/jumploop.smd");
  EXPECT_EQ(scene.bones.size(), 29u);
  EXPECT_TRUE(scene.meshes.empty());
  EXPECT_TRUE(scene.materials.empty());
  ASSERT_EQ(scene.animations.size(), 1u);
  const Animation& animation = scene.animations[0];
  EXPECT_EQ(animation.name, "jumploop");
  EXPECT_EQ(animation.frame_count(), 380); // grep -c '^time': times 0..379
  EXPECT_EQ(animation.first_frame, 0);
  // Line after `time 379`: "  2   -0.000008 0.000009 5.704314 0.000001 -2.967150 -0.091278".
  const BonePose& pose = animation.pose(379, 2);
  EXPECT_EQ(pose.position, glm::vec3(-0.000008f, 0.000009f, 5.704314f));
  EXPECT_EQ(pose.rotation, glm::vec3(0.000001f, -2.967150f, -0.091278f));
}

TEST(SmdCorpus, LosslessRoundTripIsBitExact) {
  GB_REQUIRE_CORPUS(corpus);
  const SmdWriteOptions lossless{.lossless = true, .weight_links = true};
  for (const fs::path& file : corpus_smds(corpus)) {
    SCOPED_TRACE(file.string());
    const Scene scene = read_smd(file);
    const Scene back = parse_smd(write_back(scene, lossless), file.string());
    EXPECT_EQ(back.bones, scene.bones);
    EXPECT_EQ(back.meshes, scene.meshes);
    EXPECT_EQ(back.materials, scene.materials);
    EXPECT_EQ(back.animations, scene.animations);
    EXPECT_EQ(float_bits(back), float_bits(scene));
  }
}

TEST(SmdCorpus, DefaultModeRoundTripWithinSixDecimals) {
  GB_REQUIRE_CORPUS(corpus);
  for (const char* name : {"smd/holy_grailref.smd", "smd/tripmine_boned_world.smd",
                           "hl-sources/headcrab/models/headcrab/jumploop.smd"}) {
    SCOPED_TRACE(name);
    const Scene scene = read_smd(corpus / name);
    const Scene back =
        parse_smd(write_back(scene, {.lossless = false, .weight_links = true}), name);
    const std::vector<uint32_t> a = float_bits(scene), b = float_bits(back);
    ASSERT_EQ(a.size(), b.size());
    for (size_t i = 0; i < a.size(); ++i) {
      const float x = std::bit_cast<float>(a[i]), y = std::bit_cast<float>(b[i]);
      ASSERT_NEAR(x, y, 5e-7 + std::abs(x) * 1.2e-7) << "float " << i;
    }
  }
}

} // namespace
} // namespace gb

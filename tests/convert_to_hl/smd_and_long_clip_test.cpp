// Every input kind converts, or says why not (issue #17 §3): a lone reference SMD goes through
// the same preparation as glTF (textures beside it, one idle sequence or its animation), an
// animation-only SMD is a clear error, the compiler refuses meshes without body parts, and a
// long clip over many bones that overflows the format's 16-bit channel offsets (like the
// Khronos BrainStem) is fitted: split into consecutive sequences, or resampled.
#include "cli/convert_command.h"
#include "core/error.h"
#include "core/file_source.h"
#include "core/to_goldsrc/prepare.h"
#include "exporters/gltf/gltf_writer.h"
#include "exporters/mdl/mdl_compiler.h"
#include "formats/mdl/mdl_layout.h"
#include "formats/mdl/pose.h"
#include "importers/bmp/bmp_reader.h"
#include "importers/mdl/mdl_reader.h"
#include "importers/smd/smd_reader.h"
#include "tests/support/test_support.h"

#include <algorithm>
#include <cmath>
#include <random>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

namespace gb::test {
namespace {

namespace fs = std::filesystem;

struct Converted {
  compiled::Model model;
  std::vector<std::string> messages;
};

Converted convert(const fs::path& in, const fs::path& out, const std::string& fit = "split") {
  cli::ConvertRequest request;
  request.input = in;
  request.output = out;
  request.fit_animation = fit;
  Converted c;
  request.messages = &c.messages;
  cli::run_convert(request);
  DiskFileSource disk;
  c.model = read_mdl(out, disk);
  return c;
}

size_t triangle_count(const compiled::Model& model) {
  size_t triangles = 0;
  for (const auto& part : model.body_parts)
    for (const auto& sub : part.models)
      for (const auto& mesh : sub.meshes) triangles += size_t(mesh.triangle_count);
  return triangles;
}

bool has_line(const std::vector<std::string>& lines, const std::string& piece) {
  for (const std::string& line : lines)
    if (line.find(piece) != std::string::npos) return true;
  return false;
}

TEST(LoneSmd, ReferenceSmdsOfTheCorpusConvertToModelsWithTheirTriangles) {
  GB_REQUIRE_CORPUS(corpus);
  for (const char* relative :
       {"smd/holy_grailref.smd", "smd/tripmine_boned_world.smd", "smd/triangle.smd",
        "hl-sources/headcrab/models/headcrab/reference.smd"}) {
    SCOPED_TRACE(relative);
    const fs::path smd = corpus / relative;
    const Scene source = read_smd(smd);
    size_t source_triangles = 0;
    for (const Mesh& mesh : source.meshes) source_triangles += mesh.triangles.size();
    const Converted c = convert(smd, scratch_dir("lone_smd_" + smd.stem().string()) / "out.mdl");
    EXPECT_GT(triangle_count(c.model), 0u);
    EXPECT_LE(triangle_count(c.model), source_triangles); // degenerate ones may go
    EXPECT_GE(triangle_count(c.model) * 10, source_triangles * 9);
    ASSERT_EQ(c.model.sequences.size(), 1u);
    EXPECT_EQ(c.model.sequences[0].name, "idle");
    EXPECT_EQ(c.model.sequences[0].frame_count, 1);
    EXPECT_FALSE(c.model.textures.empty());
  }
}

TEST(LoneSmd, TexturesBesideTheSmdAreUsedAsBmpKeptExactAndTgaQuantised) {
  GB_REQUIRE_CORPUS(corpus);
  // holygrail.tga lies beside holy_grailref.smd.
  const Converted tga =
      convert(corpus / "smd/holy_grailref.smd", scratch_dir("lone_smd_tga") / "grail.mdl");
  ASSERT_EQ(tga.model.textures.size(), 1u);
  EXPECT_FALSE(has_line(tga.messages, "not found beside it"));
  EXPECT_GT(tga.model.textures[0].width, 8);
  // The headcrab's BMPs, copied beside its reference SMD, stay the 8-bit textures they are.
  const fs::path dir = scratch_dir("lone_smd_bmp");
  const fs::path crab = corpus / "hl-sources/headcrab/models/headcrab";
  fs::copy_file(crab / "reference.smd", dir / "reference.smd",
                fs::copy_options::overwrite_existing);
  for (const auto& entry : fs::directory_iterator(corpus / "hl-sources/headcrab/textures/headcrab"))
    fs::copy_file(entry.path(), dir / entry.path().filename(),
                  fs::copy_options::overwrite_existing);
  const Converted c = convert(dir / "reference.smd", dir / "crab.mdl");
  EXPECT_FALSE(has_line(c.messages, "not found beside it"));
  ASSERT_EQ(c.model.textures.size(), read_smd(crab / "reference.smd").materials.size());
  for (const compiled::Texture& texture : c.model.textures) {
    SCOPED_TRACE(texture.name);
    const Image bmp = read_bmp(dir / texture.name); // "transparent section.bmp" keeps its name
    EXPECT_EQ(texture.width, bmp.width);
    EXPECT_EQ(texture.height, bmp.height);
    EXPECT_TRUE(texture.pixels == bmp.pixels);
    EXPECT_TRUE(texture.palette == bmp.palette);
  }
}

TEST(LoneSmd, AnimationOnlySmdIsAClearError) {
  GB_REQUIRE_CORPUS(corpus);
  const fs::path walk = corpus / "hl-sources/headcrab/models/headcrab/walk.smd";
  const fs::path out = scratch_dir("lone_smd_animation") / "walk.mdl";
  cli::ConvertRequest request;
  request.input = walk;
  request.output = out;
  std::vector<std::string> messages;
  request.messages = &messages;
  try {
    cli::run_convert(request);
    ADD_FAILURE() << "converted an animation SMD";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(walk.string()), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("animation SMD"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(out));
}

TEST(LoneSmd, CompilerRefusesMeshesWithoutBodyParts) {
  GB_REQUIRE_CORPUS(corpus);
  const Scene scene = read_smd(corpus / "smd/triangle.smd"); // no QC: no $body
  CompileOptions options;
  options.source_name = "triangle.smd";
  try {
    (void)compile_model(scene, options);
    ADD_FAILURE() << "compiled a model without body parts";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("no body parts"), std::string::npos) << e.what();
  }
}

// A BrainStem-like scene: many bones, one long clip of varied (noisy) rotations and root
// positions, so that run-length encoding saves nothing; one triangle per bone keeps every bone.
// With `noisy_bones` >= 0 only the first that many bones move (positions too), the others hold
// a still pose.
Scene long_clip_scene(int bones, int frames, int noisy_bones = -1) {
  Scene scene;
  std::mt19937 random(17);
  std::uniform_real_distribution<float> noise(-0.6f, 0.6f);
  for (int b = 0; b < bones; ++b) {
    Bone bone;
    bone.name = "bone" + std::to_string(b);
    bone.parent = b == 0 ? -1 : (b - 1) / 3;
    bone.rest.position = b == 0 ? glm::vec3(0.0f) : glm::vec3(4.0f, 0.0f, 1.0f);
    scene.bones.push_back(bone);
  }
  Material material;
  material.name = "paint";
  material.base_color = {0.6f, 0.5f, 0.4f, 1.0f};
  scene.materials.push_back(material);
  Mesh mesh;
  mesh.name = "body";
  for (int b = 0; b < bones; ++b) {
    Triangle t;
    const glm::vec3 at(float(b % 8) * 3.0f, float(b / 8) * 3.0f, 0.0f);
    const glm::vec3 corners[3] = {at, at + glm::vec3(2, 0, 0), at + glm::vec3(0, 2, 1)};
    for (int c = 0; c < 3; ++c) {
      t.corners[size_t(c)].position = corners[c];
      t.corners[size_t(c)].bone = b;
      t.corners[size_t(c)].uv = {0.1f * float(c), 0.5f};
    }
    mesh.triangles.push_back(t);
  }
  for (const Bone& bone : scene.bones) mesh.bind_pose.push_back(bone.rest);
  scene.meshes.push_back(mesh);
  Animation clip;
  clip.name = "animation0";
  clip.bone_count = bones;
  clip.bone_present.assign(size_t(bones), 1);
  for (int f = 0; f < frames; ++f)
    for (int b = 0; b < bones; ++b) {
      BonePose pose = scene.bones[size_t(b)].rest;
      if (noisy_bones >= 0 && b >= noisy_bones) {
        pose.rotation = {0.1f, 0.2f, 0.3f};
      } else {
        pose.rotation = {noise(random), noise(random), noise(random)};
        if (b == 0 || noisy_bones >= 0)
          pose.position += glm::vec3(noise(random), noise(random), noise(random)) * 10.0f;
      }
      clip.poses.push_back(pose);
    }
  scene.animations.push_back(clip);
  return scene;
}

constexpr int kBones = 60, kFrames = 400;

fs::path write_long_clip(const std::string& name) {
  const fs::path glb = scratch_dir(name) / "longclip.glb";
  write_gltf(long_clip_scene(kBones, kFrames), glb);
  return glb;
}

TEST(LongClip, OverflowsTheChannelOffsetsWithoutFitting) {
  Scene scene = long_clip_scene(kBones, kFrames);
  GoldsrcOptions prepare;
  prepare.source = "longclip.glb";
  prepare_for_goldsrc(scene, prepare);
  CompileOptions options;
  options.source_name = "longclip.glb";
  try {
    (void)compile_model(scene, options);
    ADD_FAILURE() << "the test clip fits the 16-bit offsets as it is";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("longclip.glb"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("16-bit"), std::string::npos) << e.what();
  }
}

TEST(LongClip, IsSplitIntoConsecutiveSequencesThatShareTheirEndFrames) {
  const fs::path glb = write_long_clip("long_clip_split");
  const Converted c = convert(glb, glb.parent_path() / "longclip.mdl");
  ASSERT_GE(c.model.sequences.size(), 2u);
  EXPECT_EQ(c.model.sequences[0].name, "animation0");
  EXPECT_EQ(c.model.sequences[1].name, "animation0_2");
  int frames = 0;
  for (size_t s = 0; s < c.model.sequences.size(); ++s) {
    frames += c.model.sequences[s].frame_count - (s > 0 ? 1 : 0);
    EXPECT_TRUE(
        has_line(c.messages, "sequence \"" + c.model.sequences[s].name + "\" starts at frame"));
  }
  EXPECT_EQ(frames, kFrames);
  EXPECT_TRUE(has_line(c.messages, glb.string() + ": sequence \"animation0\" (400 frames)"));
  // The end frame of one part is the start frame of the next.
  for (size_t s = 0; s + 1 < c.model.sequences.size(); ++s) {
    const auto end = mdl::sequence_pose(c.model, int(s), 0, c.model.sequences[s].frame_count - 1);
    const auto start = mdl::sequence_pose(c.model, int(s + 1), 0, 0);
    for (size_t b = 0; b < end.size(); ++b)
      EXPECT_LT(glm::distance(end[b].rotation, start[b].rotation), 1e-3f) << s << " bone " << b;
  }
}

TEST(LongClip, ResampleLowersTheRateUntilItFits) {
  const fs::path glb = write_long_clip("long_clip_resample");
  const Converted c = convert(glb, glb.parent_path() / "longclip.mdl", "resample");
  ASSERT_EQ(c.model.sequences.size(), 1u);
  const compiled::Sequence& s = c.model.sequences[0];
  EXPECT_LT(s.frame_count, kFrames);
  // Same duration: (frames - 1) / fps.
  EXPECT_NEAR(float(s.frame_count - 1) / s.fps, float(kFrames - 1) / 30.0f, 1e-3f);
  EXPECT_TRUE(has_line(c.messages, "resampled from 30 to"));
}

// The largest entry-to-stream distance with the streams in Valve's (bone, channel) order.
size_t valve_order_largest_offset(const compiled::Sequence& sequence, size_t bones) {
  const size_t entries = bones * 12; // one blend of mstudioanim_t (6 x uint16)
  size_t data = 0, largest = 0;
  for (size_t bone = 0; bone < bones; ++bone)
    for (const std::vector<uint16_t>& stream : sequence.blends[0][bone].channels) {
      if (stream.empty()) continue;
      largest = std::max(largest, entries - bone * 12 + data);
      data += stream.size() * 2;
    }
  return largest;
}

// Three bones hold nearly all the data, first in Valve's order: the streams of the still bones
// after them would start too far from their entries. Ordering the streams alone fits the clip,
// without splitting it, and the model poses as the source.
// Chosen so that the three bones' 18 streams (about 2 bytes a frame each) overflow Valve's
// order by less than one stream.
constexpr int kFewBonesFrames = 1550;

TEST(LongClip, OrderingTheChannelDataFitsAClipWhoseDataSitsOnFewBones) {
  const Scene source = long_clip_scene(kBones, kFewBonesFrames, 3);
  const fs::path glb = scratch_dir("long_clip_order") / "fewbones.glb";
  write_gltf(source, glb);
  Scene valve_order = long_clip_scene(kBones, kFewBonesFrames, 3);
  GoldsrcOptions prepare;
  prepare_for_goldsrc(valve_order, prepare);
  const compiled::Model compiled = compile_model(valve_order, {}); // fits: no error
  EXPECT_GT(valve_order_largest_offset(compiled.sequences[0], compiled.bones.size()), 65535u);
  const Converted c = convert(glb, glb.parent_path() / "fewbones.mdl");
  ASSERT_EQ(c.model.sequences.size(), 1u);
  EXPECT_FALSE(has_line(c.messages, "split into"));
  EXPECT_EQ(c.model.sequences[0].frame_count, kFewBonesFrames);
  for (int frame : {0, kFewBonesFrames / 2, kFewBonesFrames - 1}) {
    const std::vector<BonePose> pose = mdl::sequence_pose(c.model, 0, 0, frame);
    const glm::vec3 p = source.animations[0].pose(frame, 1).position; // bone1: moves, not turned
    const glm::vec3 q = pose[1].position;
    EXPECT_LT(glm::distance(p, q), 0.05f) << "frame " << frame;
    const glm::vec3 still = pose[size_t(kBones - 1)].rotation;
    EXPECT_LT(glm::distance(still, glm::vec3(0.1f, 0.2f, 0.3f)), 1e-3f) << "frame " << frame;
  }
}

} // namespace
} // namespace gb::test

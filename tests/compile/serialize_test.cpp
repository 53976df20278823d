// serialize_model / write_model_files on a compiled cube: header offsets, alignment, exact
// length, determinism, external textures, group files, name limits.
#include "exporters/mdl/geometry_steps.h"
#include "exporters/mdl/mdl_compiler.h"
#include "formats/mdl/mdl_layout.h"
#include "formats/mdl/triangle_commands.h"
#include "tests/compile/cube_scene.h"
#include "tests/support/test_support.h"

#include "core/error.h"
#include "core/files.h"

#include <cstring>
#include <gtest/gtest.h>

namespace gb {
namespace {

compiled::Sequence sequence(const std::string& name, int group, size_t bones) {
  compiled::Sequence seq;
  seq.name = name;
  seq.group = group;
  seq.frame_count = 3;
  seq.events.push_back({1, 1004, "sound.wav"});
  seq.pivots.push_back({{0, 0, 0}, 0, 2});
  seq.blends.assign(1, std::vector<compiled::BoneAnimation>(bones));
  // Bone 0 X: three explicit values (header valid = 3, total = 3).
  seq.blends[0][0].channels[0] = {uint16_t(3 | (3 << 8)), 0, 10, 20};
  seq.blends[0][1].channels[5] = {uint16_t(1 | (3 << 8)), 7};
  return seq;
}

compiled::Model cube_model() {
  const Scene scene = test::cube_scene();
  const compile::BoneTable table = test::cube_bones(scene);
  compiled::Model model;
  model.name = "models/cube.mdl";
  model.bones = table.bones;
  compile::compile_geometry(scene, table, {}, model, nullptr);
  model.sequences.push_back(sequence("idle", 0, model.bones.size()));
  model.sequences.push_back(sequence("walk", 1, model.bones.size()));
  model.sequence_groups = {{"default", ""}, {"anims", "models\\cube01.mdl"}};
  model.controllers.push_back({1, kMotionZR, -30.0f, 30.0f, 0});
  model.attachments.push_back({"", 1, {1, 2, 3}});
  model.hitboxes.push_back({0, 0, {0, 0, 0}, {10, 10, 10}});
  model.eye_position = {0, 0, 5};
  return model;
}

template <class T> T at(const std::string& bytes, int32_t offset) {
  T value;
  std::memcpy(&value, bytes.data() + offset, sizeof(T));
  return value;
}

TEST(Serialize, HeaderOffsetsAreAlignedAndLengthIsExact) {
  const MdlFiles files = serialize_model(cube_model());
  const auto h = at<mdl::Header>(files.main, 0);
  EXPECT_EQ(h.id, mdl::kIdentStudio);
  EXPECT_EQ(h.version, 10);
  EXPECT_STREQ(h.name, "models/cube.mdl");
  EXPECT_EQ(size_t(h.length), files.main.size());
  EXPECT_EQ(h.boneindex, 244);
  EXPECT_EQ(h.numbones, 2);
  EXPECT_EQ(h.numseq, 2);
  EXPECT_EQ(h.numseqgroups, 2);
  EXPECT_EQ(h.numtextures, 1);
  EXPECT_EQ(h.numskinref, 1);
  EXPECT_EQ(h.numskinfamilies, 1);
  EXPECT_EQ(h.numbodyparts, 1);
  EXPECT_EQ(h.soundtable, 0);
  for (int32_t offset : {h.boneindex, h.bonecontrollerindex, h.hitboxindex, h.seqindex,
                         h.seqgroupindex, h.textureindex, h.texturedataindex, h.skinindex,
                         h.bodypartindex, h.attachmentindex, h.transitionindex}) {
    EXPECT_EQ(offset % 4, 0);
    EXPECT_LE(size_t(offset), files.main.size());
  }
  // Pixel data is last: first texture's pixels + palette end the file (after alignment).
  const auto tex = at<mdl::Texture>(files.main, h.textureindex);
  EXPECT_EQ(tex.index, h.texturedataindex);
  EXPECT_EQ(size_t(tex.index + tex.width * tex.height + 768), files.main.size());
  EXPECT_STREQ(tex.name, "skin.bmp");
}

TEST(Serialize, SequencesGeometryAndCommandsReadBack) {
  const compiled::Model model = cube_model();
  const MdlFiles files = serialize_model(model);
  const std::string& f = files.main;
  const auto h = at<mdl::Header>(f, 0);
  const auto bone1 = at<mdl::Bone>(f, h.boneindex + int32_t(sizeof(mdl::Bone)));
  EXPECT_STREQ(bone1.name, "child");
  EXPECT_EQ(bone1.parent, 0);
  const auto seq0 = at<mdl::SequenceDesc>(f, h.seqindex);
  EXPECT_STREQ(seq0.label, "idle");
  EXPECT_EQ(seq0.numframes, 3);
  EXPECT_EQ(seq0.numevents, 1);
  EXPECT_EQ(at<mdl::Event>(f, seq0.eventindex).event, 1004);
  EXPECT_STREQ(at<mdl::Event>(f, seq0.eventindex).options, "sound.wav");
  // Channel 0 of bone 0: offset from the entry to the stream.
  const auto anim = at<mdl::Anim>(f, seq0.animindex);
  ASSERT_NE(anim.offset[0], 0);
  EXPECT_EQ(at<uint16_t>(f, seq0.animindex + anim.offset[0] + 4), 10);
  EXPECT_EQ(anim.offset[1], 0);
  // Group 1's animation is in the group file, relative to it.
  const auto seq1 = at<mdl::SequenceDesc>(f, h.seqindex + int32_t(sizeof(mdl::SequenceDesc)));
  EXPECT_EQ(seq1.seqgroup, 1);
  ASSERT_EQ(files.groups.size(), 1u);
  const std::string& g = files.groups[0];
  const auto gh = at<mdl::SequenceHeader>(g, 0);
  EXPECT_EQ(gh.id, mdl::kIdentSequence);
  EXPECT_EQ(size_t(gh.length), g.size());
  EXPECT_STREQ(gh.name, "models\\cube01.mdl");
  EXPECT_EQ(seq1.animindex, 76);
  const auto ganim = at<mdl::Anim>(g, seq1.animindex);
  EXPECT_EQ(at<uint16_t>(g, seq1.animindex + ganim.offset[0] + 6), 20);
  // Geometry: the model's triangles decode from the stored command stream.
  const auto part = at<mdl::BodyPart>(f, h.bodypartindex);
  const auto m = at<mdl::Model>(f, part.modelindex);
  EXPECT_STREQ(m.name, "cube_ref");
  EXPECT_EQ(m.numverts, 8);
  EXPECT_EQ(m.numnorms, 10);
  ASSERT_EQ(m.nummesh, 1);
  const auto mesh = at<mdl::Mesh>(f, m.meshindex);
  EXPECT_EQ(mesh.numtris, 12);
  int32_t p = mesh.triindex;
  compiled::Mesh read;
  for (int16_t n; (n = at<int16_t>(f, p)) != 0;) {
    p += 2;
    compiled::TriangleCommand cmd;
    cmd.fan = n < 0;
    for (int i = 0; i < std::abs(n); ++i, p += 8) {
      const auto r = at<mdl::TriVertex>(f, p);
      cmd.corners.push_back({r.vertindex, r.normindex, r.s, r.t});
    }
    read.commands.push_back(cmd);
  }
  const auto& expected = model.body_parts[0].models[0].meshes[0].commands;
  EXPECT_EQ(mdl::mesh_triangles(read).size(), 12u);
  ASSERT_EQ(read.commands.size(), expected.size());
  for (size_t i = 0; i < expected.size(); ++i)
    EXPECT_EQ(read.commands[i].corners.size(), expected[i].corners.size());
  const auto v0 = at<mdl::Vec3>(f, m.vertindex);
  EXPECT_EQ(v0.x, model.body_parts[0].models[0].vertices[0].x);
}

TEST(Serialize, IsByteDeterministic) {
  const compiled::Model model = cube_model();
  const MdlFiles a = serialize_model(model), b = serialize_model(model);
  EXPECT_EQ(a.main, b.main);
  EXPECT_EQ(a.groups, b.groups);
  EXPECT_EQ(a.textures, b.textures);
}

TEST(Serialize, ExternalTexturesGoToTheTFile) {
  compiled::Model model = cube_model();
  model.external_textures = true;
  const MdlFiles files = serialize_model(model);
  const auto h = at<mdl::Header>(files.main, 0);
  EXPECT_EQ(h.numtextures, 0);
  EXPECT_EQ(h.textureindex, 0);
  EXPECT_EQ(h.texturedataindex, 0);
  EXPECT_EQ(h.numskinref, 0);
  EXPECT_EQ(h.numskinfamilies, 0);
  EXPECT_EQ(h.skinindex, 0);
  ASSERT_FALSE(files.textures.empty());
  const auto t = at<mdl::Header>(files.textures, 0);
  EXPECT_EQ(t.id, mdl::kIdentStudio);
  EXPECT_EQ(t.name[0], '\0');
  EXPECT_EQ(t.boneindex, 0);
  EXPECT_EQ(t.numtextures, 1);
  EXPECT_EQ(size_t(t.length), files.textures.size());
  EXPECT_EQ(t.textureindex, 244);
}

TEST(Serialize, TooLongNamesAreErrorsNamingTheName) {
  compiled::Model model = cube_model();
  model.bones[1].name = std::string(32, 'b');
  try {
    serialize_model(model);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(std::string(32, 'b')), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("31"), std::string::npos);
  }
  model.bones[1].name = std::string(31, 'b'); // fits with its NUL
  EXPECT_NO_THROW(serialize_model(model));
}

TEST(Serialize, WriteModelFilesWritesCompanionsBesideTheMainFile) {
  compiled::Model model = cube_model();
  model.external_textures = true;
  const MdlFiles files = serialize_model(model);
  const auto dir = test::scratch_dir("compile_write_files");
  write_model_files(files, dir / "sub" / "cube.mdl");
  EXPECT_EQ(read_file(dir / "sub" / "cube.mdl"), files.main);
  EXPECT_EQ(read_file(dir / "sub" / "cubeT.mdl"), files.textures);
  EXPECT_EQ(read_file(dir / "sub" / "cube01.mdl"), files.groups[0]);
}

} // namespace
} // namespace gb

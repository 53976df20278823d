// Every corpus .mdl reads or gives its clean error; header and content values of man (with
// manT/man01), chrome_sphere, b_sentry (with b_sentryt) and null were extracted independently
// by mdl_expected_values.py (struct.unpack only) or come from corpus/MANIFEST.md.
#include "core/error.h"
#include "core/file_source.h"
#include "core/files.h"
#include "formats/mdl/anim_decode.h"
#include "formats/mdl/pose.h"
#include "formats/mdl/triangle_commands.h"
#include "importers/mdl/mdl_reader.h"
#include "tests/support/test_support.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>

namespace {

namespace fs = std::filesystem;
using namespace gb;

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

bool any_contains(const std::vector<std::string>& lines, const std::string& part) {
  for (const std::string& line : lines)
    if (contains(line, part)) return true;
  return false;
}

int triangle_count(const compiled::SubModel& sub) {
  int n = 0;
  for (const compiled::Mesh& mesh : sub.meshes) n += int(mdl::mesh_triangles(mesh).size());
  return n;
}

compiled::Model read(const fs::path& path, std::vector<std::string>* warnings = nullptr) {
  return read_mdl(path, DiskFileSource(), warnings);
}

TEST(MdlCorpus, EveryFileReadsOrGivesItsCleanError) {
  GB_REQUIRE_CORPUS(corpus);
  int studio = 0, groups = 0, foreign = 0;
  for (const char* dir : {"mdl", "reference-mdl"})
    for (const auto& entry : fs::recursive_directory_iterator(corpus / dir)) {
      if (entry.path().extension() != ".mdl") continue;
      const std::string bytes = read_file(entry.path());
      const std::string ident = bytes.substr(0, 4);
      SCOPED_TRACE(entry.path().string());
      if (ident == "IDST") {
        ++studio;
        std::vector<std::string> warnings;
        EXPECT_NO_THROW(read(entry.path(), &warnings));
      } else if (ident == "IDSQ") {
        ++groups;
        try {
          read(entry.path());
          ADD_FAILURE() << "a group file read as a model";
        } catch (const Error& e) {
          EXPECT_TRUE(contains(e.what(), "sequence group file, open the main model")) << e.what();
          EXPECT_TRUE(contains(e.what(), "byte 0")) << e.what();
        }
      } else {
        ++foreign;
        try {
          read(entry.path());
          ADD_FAILURE() << "a foreign file read as a model";
        } catch (const Error& e) {
          EXPECT_TRUE(contains(e.what(), "'MDL7' version 0")) << e.what();
          EXPECT_TRUE(contains(e.what(), "not a GoldSrc")) << e.what();
        }
      }
    }
  // MANIFEST: 32 mdl files = 21 IDST + 10 IDSQ + 1 MDL7; plus 8 reference models.
  EXPECT_EQ(studio, 21 + 8);
  EXPECT_EQ(groups, 10);
  EXPECT_EQ(foreign, 1);
}

TEST(MdlCorpus, ManWithItsTextureAndGroupFiles) {
  GB_REQUIRE_CORPUS(corpus);
  std::vector<std::string> warnings;
  const compiled::Model m = read(corpus / "mdl/assimp-hl1/man.mdl", &warnings);
  EXPECT_EQ(m.name, "../../compiled_models/man.mdl");
  EXPECT_EQ(m.eye_position, glm::vec3(0, 0, 72));
  EXPECT_EQ(m.min, glm::vec3(-16, -16, 0));
  EXPECT_EQ(m.bbmax, glm::vec3(16, 16, 72));
  ASSERT_EQ(m.bones.size(), 8u);
  EXPECT_EQ(m.bones[0].name, "Root");
  EXPECT_EQ(m.bones[7].name, "Neck");
  EXPECT_EQ(m.bones[7].parent, 4);
  EXPECT_NEAR(m.bones[1].value[1], 4.052456, 1e-6);
  EXPECT_NEAR(m.bones[5].value[3], -3.141592, 1e-6);
  EXPECT_NEAR(m.bones[0].scale[5], 9.58767196e-05, 1e-12);
  ASSERT_EQ(m.controllers.size(), 3u);
  EXPECT_EQ(m.controllers[0].bone, 7);
  EXPECT_EQ(m.controllers[0].type, 16u);
  EXPECT_EQ(m.controllers[0].start, -60.0f);
  EXPECT_EQ(m.controllers[2].type, 2u);
  EXPECT_EQ(m.controllers[2].end, 5.0f);
  EXPECT_EQ(m.controllers[2].index, 2);
  EXPECT_EQ(m.hitboxes.size(), 6u);
  ASSERT_EQ(m.attachments.size(), 2u);
  EXPECT_EQ(m.attachments[0].bone, 6);
  EXPECT_EQ(m.attachments[1].origin, glm::vec3(0, 3.5f, 0));
  ASSERT_EQ(m.sequences.size(), 3u);
  const compiled::Sequence& walk = m.sequences[1];
  EXPECT_EQ(walk.name, "walk");
  EXPECT_EQ(walk.fps, 30.0f);
  EXPECT_EQ(walk.flags, 1);
  EXPECT_EQ(walk.activity, 3);
  EXPECT_EQ(walk.frame_count, 26);
  ASSERT_EQ(walk.events.size(), 2u);
  EXPECT_EQ(walk.events[1].frame, 13);
  EXPECT_EQ(walk.events[1].event, 1004);
  EXPECT_EQ(walk.events[1].options, "common/npc_step3.wav");
  EXPECT_EQ(m.sequences[2].blends.size(), 4u);
  EXPECT_EQ(m.sequences[2].fps, 25.0f);
  // Root ZR of walk is 32767 at every frame (python decode of the file).
  const auto zr = mdl::decode_channel(walk.blends[0][0].channels[5], 26).values;
  EXPECT_EQ(zr, std::vector<int16_t>(26, 32767));
  ASSERT_EQ(m.sequence_groups.size(), 2u);
  EXPECT_EQ(m.sequence_groups[0].label, "default");
  // Textures come from manT.mdl: 5 textures, 2 families of 3 slots.
  EXPECT_TRUE(m.external_textures);
  ASSERT_EQ(m.textures.size(), 5u);
  EXPECT_EQ(m.textures[3].name, "UpperBody_Yellow.bmp");
  EXPECT_EQ(m.textures[2].width, 32);
  EXPECT_EQ(m.textures[4].height, 32);
  EXPECT_EQ(m.textures[0].pixels.size(), 28u * 32u);
  EXPECT_EQ(m.textures[1].pixels[0], 210);
  EXPECT_EQ(m.textures[1].palette[767], 255);
  EXPECT_EQ(m.skin_ref_count, 3);
  EXPECT_EQ(m.skin_families, (std::vector<std::vector<int16_t>>{{0, 1, 2}, {3, 4, 2}}));
  ASSERT_EQ(m.body_parts.size(), 2u);
  EXPECT_EQ(m.body_parts[1].name, "heads");
  ASSERT_EQ(m.body_parts[1].models.size(), 3u);
  EXPECT_EQ(m.body_parts[1].models[2].name, "reference_head3");
  EXPECT_EQ(m.body_parts[0].models[0].vertices.size(), 40u);
  EXPECT_EQ(m.body_parts[0].models[0].normals.size(), 30u);
  EXPECT_EQ(triangle_count(m.body_parts[0].models[0]), 60);
  EXPECT_EQ(triangle_count(m.body_parts[1].models[0]), 12);
  EXPECT_EQ(triangle_count(m.body_parts[1].models[1]), 6);
  EXPECT_EQ(triangle_count(m.body_parts[1].models[2]), 112);
  EXPECT_EQ(m.body_parts[0].models[0].vertex_bones[0], 5);
  EXPECT_NEAR(m.body_parts[0].models[0].vertices[0].y, 3.58, 1e-6);
}

TEST(MdlCorpus, ManBindPoseIsSaneAndReferenceSequenceIsItsTurn) {
  GB_REQUIRE_CORPUS(corpus);
  const compiled::Model m = read(corpus / "mdl/assimp-hl1/man.mdl");
  const auto bind = mdl::bone_matrices(m, mdl::default_pose(m));
  const auto reference = mdl::bone_matrices(m, mdl::sequence_pose(m, 0, 0, 0));
  for (const compiled::BodyPart& part : m.body_parts)
    for (const compiled::SubModel& sub : part.models) {
      const auto a = mdl::posed_vertices(sub, bind);
      const auto b = mdl::posed_vertices(sub, reference);
      for (size_t i = 0; i < a.size(); ++i) {
        ASSERT_TRUE(std::isfinite(a[i].x) && std::isfinite(a[i].y) && std::isfinite(a[i].z));
        // Inside the model's $bbox (-16..16, -16..16, 0..72) with a small margin.
        EXPECT_LE(std::abs(a[i].x), 16.0f);
        EXPECT_LE(std::abs(a[i].y), 16.0f);
        EXPECT_GE(a[i].z, -1.0f);
        EXPECT_LE(a[i].z, 72.0f);
        // coordinates.md §1: the `reference` sequence poses every vertex at (-y, x, z) of the
        // bind pose (measured max error 8e-5).
        EXPECT_NEAR(b[i].x, -a[i].y, 2e-4) << sub.name << " " << i;
        EXPECT_NEAR(b[i].y, a[i].x, 2e-4) << sub.name << " " << i;
        EXPECT_NEAR(b[i].z, a[i].z, 2e-4) << sub.name << " " << i;
      }
    }
}

TEST(MdlCorpus, ChromeSphere) {
  GB_REQUIRE_CORPUS(corpus);
  const compiled::Model m = read(corpus / "mdl/assimp-hl1/chrome_sphere.mdl");
  ASSERT_EQ(m.bones.size(), 1u);
  EXPECT_NEAR(m.bones[0].value[2], 0.080722, 1e-6);
  EXPECT_EQ(m.hitboxes.size(), 1u);
  ASSERT_EQ(m.sequences.size(), 1u);
  EXPECT_EQ(m.sequences[0].frame_count, 221);
  const auto& channels = m.sequences[0].blends[0][0].channels;
  const auto xr = mdl::decode_channel(channels[3], 221).values;
  EXPECT_EQ(xr[1], 291);
  EXPECT_EQ(xr[17], 2567);
  EXPECT_EQ(xr[220], -186);
  EXPECT_EQ(mdl::decode_channel(channels[4], 221).values[28], -32756);
  EXPECT_EQ(mdl::decode_channel(channels[5], 221).values[220], 16201);
  EXPECT_FALSE(m.external_textures);
  ASSERT_EQ(m.textures.size(), 1u);
  EXPECT_EQ(m.textures[0].name, "chrome_texture.bmp");
  EXPECT_EQ(m.textures[0].flags, 3);
  EXPECT_EQ(m.textures[0].width, 64);
  EXPECT_EQ(m.textures[0].pixels[0], 92);
  const compiled::SubModel& sphere = m.body_parts.at(0).models.at(0);
  EXPECT_EQ(sphere.vertices.size(), 242u);
  EXPECT_EQ(sphere.normals.size(), 222u);
  EXPECT_EQ(triangle_count(sphere), 480);
}

TEST(MdlCorpus, NsSentryFindsLowerCaseTextureFile) {
  GB_REQUIRE_CORPUS(corpus);
  const compiled::Model m = read(corpus / "mdl/ns/b_sentry.mdl");
  EXPECT_EQ(m.name, "H:\\SDK2\\SDK\\Weapon Models\\NS\\b_sentry.mdl");
  ASSERT_EQ(m.bones.size(), 12u);
  EXPECT_EQ(m.bones[11].name, "D_sentry_barrel");
  EXPECT_EQ(m.bones[11].parent, 10);
  EXPECT_EQ(m.bones[1].controller[5], 0);
  ASSERT_EQ(m.controllers.size(), 2u);
  EXPECT_EQ(m.controllers[0].type, 32800u); // ZR | RLOOP
  EXPECT_EQ(m.controllers[0].end, 360.0f);
  EXPECT_EQ(m.hitboxes.size(), 11u);
  ASSERT_EQ(m.sequences.size(), 6u);
  EXPECT_EQ(m.sequences[1].name, "fire");
  ASSERT_EQ(m.sequences[1].events.size(), 8u);
  EXPECT_EQ(m.sequences[1].events[4].frame, 8);
  EXPECT_EQ(m.sequences[1].events[2].options, "31");
  EXPECT_EQ(m.sequences[5].frame_count, 21);
  ASSERT_EQ(m.textures.size(), 2u);
  EXPECT_EQ(m.textures[0].name, "turret_sentry2.bmp");
  EXPECT_EQ(m.textures[0].pixels[0], 255);
  EXPECT_EQ(m.textures[0].palette[0], 138);
  EXPECT_EQ(m.textures[1].palette[767], 1);
  EXPECT_EQ(m.skin_families, (std::vector<std::vector<int16_t>>{{0, 1}}));
  const compiled::SubModel& body = m.body_parts.at(0).models.at(0);
  EXPECT_EQ(body.vertices.size(), 309u);
  EXPECT_EQ(body.normals.size(), 426u);
  EXPECT_EQ(triangle_count(body), 582);
}

TEST(MdlCorpus, NullModelHasOnlyATexture) {
  GB_REQUIRE_CORPUS(corpus);
  std::vector<std::string> warnings;
  const compiled::Model m = read(corpus / "mdl/ns/null.mdl", &warnings);
  EXPECT_TRUE(m.bones.empty());
  EXPECT_TRUE(m.body_parts.empty());
  EXPECT_TRUE(m.sequences.empty());
  EXPECT_TRUE(m.sequence_groups.empty());
  ASSERT_EQ(m.textures.size(), 1u);
  EXPECT_EQ(m.textures[0].name, "black.bmp");
  EXPECT_EQ(m.textures[0].width, 24);
  EXPECT_EQ(m.skin_families, (std::vector<std::vector<int16_t>>{{0}}));
  EXPECT_TRUE(any_contains(warnings, "texture-only"));
}

TEST(MdlCorpus, QuirksAreAcceptedWithWarnings) {
  GB_REQUIRE_CORPUS(corpus);
  std::vector<std::string> warnings;
  read(corpus / "mdl/ns/co_niveus/plant_pod2.mdl", &warnings); // 78717 bytes, length 78712
  EXPECT_TRUE(any_contains(warnings, "5 bytes after `length`"));
  // bilebomb's 64-byte name has no NUL: all 64 bytes are the name.
  EXPECT_EQ(read(corpus / "mdl/ns/bilebomb.mdl").name.size(), 64u);
  const compiled::Model groups =
      read(corpus / "mdl/assimp-hl1/duplicate_sequence_groups/duplicate_sequence_groups.mdl");
  ASSERT_EQ(groups.sequences.size(), 9u);
  EXPECT_EQ(groups.sequences[0].group, 1);
  EXPECT_EQ(groups.sequences[8].group, 9);
  EXPECT_EQ(groups.sequence_groups.size(), 10u);
  EXPECT_EQ(groups.sequence_groups[3].name, "models\\duplicate_sequence_groups03.mdl");
}

TEST(MdlCorpus, TextureFileAloneAndShippedTextureFileIgnored) {
  GB_REQUIRE_CORPUS(corpus);
  // Decision: a T.mdl opened by itself is a valid studio header holding only textures; it
  // reads as such (like null.mdl), with a warning pointing at the main model.
  std::vector<std::string> warnings;
  const compiled::Model t = read(corpus / "mdl/assimp-hl1/manT.mdl", &warnings);
  EXPECT_TRUE(t.bones.empty());
  EXPECT_EQ(t.textures.size(), 5u);
  EXPECT_TRUE(any_contains(warnings, "open the main model"));
  // A texture file next to a model with embedded textures is not used.
  const std::string sphere = read_file(corpus / "mdl/assimp-hl1/chrome_sphere.mdl");
  const std::string man_t = read_file(corpus / "mdl/assimp-hl1/manT.mdl");
  const compiled::Model m = parse_mdl(sphere, man_t, {}, "chrome_sphere.mdl");
  ASSERT_EQ(m.textures.size(), 1u);
  EXPECT_EQ(m.textures[0].name, "chrome_texture.bmp");
  EXPECT_FALSE(m.external_textures);
}

TEST(MdlCorpus, MissingCompanions) {
  GB_REQUIRE_CORPUS(corpus);
  const fs::path dir = corpus / "mdl/assimp-hl1/duplicate_sequence_groups";
  MemoryFileSource files;
  files.add("m/duplicate_sequence_groups.mdl", read_file(dir / "duplicate_sequence_groups.mdl"));
  try {
    read_mdl("m/duplicate_sequence_groups.mdl", files);
    FAIL() << "a sequence without its group file read";
  } catch (const Error& e) {
    EXPECT_TRUE(contains(e.what(), "sequence group 1")) << e.what();
    EXPECT_TRUE(contains(e.what(), "byte")) << e.what();
  }
  // man.mdl without manT.mdl: geometry reads, textures are missing with a warning.
  MemoryFileSource man;
  man.add("m/man.mdl", read_file(corpus / "mdl/assimp-hl1/man.mdl"));
  man.add("m/man01.mdl", read_file(corpus / "mdl/assimp-hl1/man01.mdl"));
  std::vector<std::string> warnings;
  const compiled::Model m = read_mdl("m/man.mdl", man, &warnings);
  EXPECT_TRUE(m.textures.empty());
  EXPECT_EQ(m.body_parts.size(), 2u);
  EXPECT_TRUE(any_contains(warnings, "manT.mdl was not found"));
}

} // namespace

namespace {

int32_t raw32(const std::string& b, size_t at) {
  int32_t v;
  std::memcpy(&v, b.data() + at, 4);
  return v;
}

// Valve's studiomdl writes the streams of a sequence back to back (mdl-v10.md §14), so the
// items the reader copies for one channel must end exactly where the next channel's stream
// begins: a check of the stream lengths against the file's own layout, using offsets read
// straight from the bytes.
void expect_streams_fill_their_block(const fs::path& path) {
  SCOPED_TRACE(path.string());
  const std::string b = read_file(path);
  const compiled::Model m = read_mdl(path, DiskFileSource());
  const size_t bones = m.bones.size();
  for (size_t s = 0; s < m.sequences.size(); ++s) {
    if (m.sequences[s].group != 0) continue;
    const size_t desc = size_t(raw32(b, 168)) + 176 * s;
    const size_t anim = size_t(raw32(b, desc + 124));
    std::vector<std::pair<size_t, size_t>> streams; // byte start, copied bytes
    for (size_t blend = 0; blend < m.sequences[s].blends.size(); ++blend)
      for (size_t bone = 0; bone < bones; ++bone)
        for (size_t c = 0; c < 6; ++c) {
          const size_t entry = anim + 12 * (blend * bones + bone);
          uint16_t offset;
          std::memcpy(&offset, b.data() + entry + 2 * c, 2);
          const auto& items = m.sequences[s].blends[blend][bone].channels[c];
          ASSERT_EQ(offset == 0, items.empty());
          if (offset != 0) streams.emplace_back(entry + offset, 2 * items.size());
        }
    std::sort(streams.begin(), streams.end());
    for (size_t i = 0; i + 1 < streams.size(); ++i)
      EXPECT_EQ(streams[i].first + streams[i].second, streams[i + 1].first)
          << "sequence " << s << " stream at byte " << streams[i].first;
  }
}

TEST(MdlCorpus, CopiedStreamsEndWhereTheNextBegins) {
  GB_REQUIRE_CORPUS(corpus);
  for (const char* file :
       {"mdl/assimp-hl1/man.mdl", "mdl/assimp-hl1/chrome_sphere.mdl", "mdl/ns/b_sentry.mdl",
        "mdl/ns/player/soldier/soldier.mdl", "mdl/ns/hive.mdl", "mdl/ns/v_hmg.mdl"})
    expect_streams_fill_their_block(corpus / file);
}

} // namespace

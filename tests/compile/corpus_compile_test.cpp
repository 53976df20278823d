// Every QC of the corpus (hl-sources): compiled twice byte-identically, written, read back by
// the project's MDL reader and checked against the scene, and loaded by Assimp's HL1 importer.
#include "core/file_source.h"
#include "core/strings.h"
#include "exporters/mdl/mdl_compiler.h"
#include "formats/mdl/pose.h"
#include "formats/mdl/triangle_commands.h"
#include "importers/mdl/mdl_reader.h"
#include "importers/qc/qc_reader.h"
#include "tests/support/mdl_assimp_check.h"
#include "tests/support/test_support.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <gtest/gtest.h>

namespace gb {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> corpus_qcs(const fs::path& corpus) {
  std::vector<fs::path> qcs;
  for (const auto& entry : fs::recursive_directory_iterator(corpus / "hl-sources"))
    if (entry.is_regular_file() && equals_ignore_case(entry.path().extension().string(), ".qc"))
      qcs.push_back(entry.path());
  std::sort(qcs.begin(), qcs.end());
  return qcs;
}

void check_bones(const Scene& scene, const compiled::Model& read) {
  for (const compiled::Bone& bone : read.bones) {
    const int s = find_bone(scene, bone.name);
    ASSERT_GE(s, 0) << bone.name;
    const int scene_parent = scene.bones[size_t(s)].parent;
    const std::string want = scene_parent < 0 ? "" : scene.bones[size_t(scene_parent)].name;
    const std::string got = bone.parent < 0 ? "" : read.bones[size_t(bone.parent)].name;
    EXPECT_EQ(got, want) << bone.name;
  }
}

void check_sequences(const Scene& scene, const compiled::Model& compiled,
                     const compiled::Model& read) {
  ASSERT_EQ(read.sequences.size(), scene.game.sequences.size());
  for (size_t i = 0; i < read.sequences.size(); ++i) {
    const Sequence& want = scene.game.sequences[i];
    const compiled::Sequence& got = read.sequences[i];
    EXPECT_EQ(got.name, want.name);
    EXPECT_EQ(got.fps, want.fps) << want.name;
    EXPECT_EQ(got.events.size(), want.events.size()) << want.name;
    EXPECT_EQ(got.blends.size(), want.blends.size()) << want.name;
    EXPECT_EQ(got.frame_count, compiled.sequences[i].frame_count) << want.name;
    EXPECT_GE(got.frame_count, 1) << want.name;
    const Animation& anim = scene.animations[size_t(want.blends[0])];
    if (want.frame_start == 0 && want.frame_end == 2047 && anim.first_frame == 0) {
      EXPECT_EQ(got.frame_count, anim.frame_count()) << want.name;
    }
  }
}

void check_textures(const Scene& scene, const compiled::Model& compiled,
                    const compiled::Model& read) {
  ASSERT_EQ(read.textures.size(), compiled.textures.size());
  for (size_t i = 0; i < read.textures.size(); ++i) {
    const compiled::Texture& got = read.textures[i];
    EXPECT_EQ(got.name, compiled.textures[i].name);
    EXPECT_EQ(got.width, compiled.textures[i].width) << got.name;
    EXPECT_EQ(got.height, compiled.textures[i].height) << got.name;
    EXPECT_EQ(got.flags, compiled.textures[i].flags) << got.name;
    EXPECT_EQ(got.pixels, compiled.textures[i].pixels) << got.name;
    const int m = find_material(scene, got.name);
    ASSERT_GE(m, 0) << got.name;
    const Material& mat = scene.materials[size_t(m)];
    const bool chrome = contains_ignore_case(got.name, "chrome");
    EXPECT_EQ(got.flags & ~int32_t(kChrome | kFlatshade),
              int32_t(mat.flags) & ~int32_t(kChrome | kFlatshade));
    if (!chrome)
      EXPECT_EQ(got.width, scene.images[size_t(mat.image)].width) << got.name;
    else
      EXPECT_EQ(got.flags & kChrome, int32_t(kChrome));
  }
}

void check_geometry(const Scene& scene, const compiled::Model& read) {
  ASSERT_EQ(read.body_parts.size(), scene.game.body_parts.size());
  for (size_t p = 0; p < read.body_parts.size(); ++p) {
    const BodyPart& part = scene.game.body_parts[p];
    ASSERT_EQ(read.body_parts[p].models.size(), part.models.size());
    for (size_t m = 0; m < part.models.size(); ++m) {
      const compiled::SubModel& sub = read.body_parts[p].models[m];
      const size_t want =
          part.models[m].mesh < 0 ? 0 : scene.meshes[size_t(part.models[m].mesh)].triangles.size();
      size_t counted = 0, decoded = 0;
      for (const compiled::Mesh& mesh : sub.meshes) {
        counted += size_t(mesh.triangle_count);
        decoded += mdl::mesh_triangles(mesh).size();
      }
      EXPECT_EQ(counted, want) << part.name << "/" << sub.name;
      EXPECT_EQ(decoded, want) << part.name << "/" << sub.name;
    }
  }
}

// Vertices of the first model, posed in the default pose, are where its SMD has them (when
// the SMD's skeleton is the one the bone defaults came from).
void check_bind_pose(const Scene& scene, const compiled::Model& compiled) {
  if (scene.game.body_parts.empty() || scene.game.body_parts[0].models.empty()) return;
  const BodyModel& bm = scene.game.body_parts[0].models[0];
  if (bm.mesh < 0 || bm.scale != 1.0f) return;
  const Mesh& mesh = scene.meshes[size_t(bm.mesh)];
  for (const compiled::Bone& bone : compiled.bones) {
    if (bone.scene_bone < 0 || size_t(bone.scene_bone) >= mesh.bind_pose.size()) return;
    const BonePose& pose = mesh.bind_pose[size_t(bone.scene_bone)];
    if (glm::length(pose.position - glm::vec3(bone.value[0], bone.value[1], bone.value[2])) > 1e-4f)
      return;
  }
  const auto matrices = mdl::bone_matrices(compiled, mdl::default_pose(compiled));
  const auto posed = mdl::posed_vertices(compiled.body_parts[0].models[0], matrices);
  float worst = 0.0f;
  for (const Triangle& tri : mesh.triangles)
    for (const Vertex& v : tri.corners) {
      float best = 1e9f;
      for (const glm::vec3& p : posed) best = std::min(best, glm::length(p - v.position));
      worst = std::max(worst, best);
    }
  EXPECT_LT(worst, 0.05f) << bm.name;
}

TEST(CompileCorpus, EveryQcCompilesDeterministicallyAndReadsBack) {
  GB_REQUIRE_CORPUS(corpus);
  const auto qcs = corpus_qcs(corpus);
  ASSERT_FALSE(qcs.empty());
  const fs::path scratch = test::scratch_dir("compile_corpus");
  DiskFileSource disk;
  for (const fs::path& qc : qcs) {
    SCOPED_TRACE(qc.string());
    const auto start = std::chrono::steady_clock::now();
    Scene scene;
    try {
      scene = read_qc(qc);
    } catch (const std::exception& e) {
      ADD_FAILURE() << "read_qc: " << e.what();
      continue;
    }
    CompileOptions options;
    options.source_name = qc.string();
    try {
      const compiled::Model model = compile_model(scene, options);
      const MdlFiles a = serialize_model(model);
      const MdlFiles b = serialize_model(compile_model(scene, options));
      EXPECT_EQ(a.main, b.main);
      EXPECT_EQ(a.textures, b.textures);
      EXPECT_EQ(a.groups, b.groups);
      const fs::path out = scratch / qc.stem() / (qc.stem().string() + ".mdl");
      write_model_files(a, out);
      const compiled::Model read = read_mdl(out, disk);
      check_bones(scene, read);
      check_sequences(scene, model, read);
      check_textures(scene, model, read);
      check_geometry(scene, read);
      check_bind_pose(scene, model);
      test::check_with_assimp(out, read);
      const double ms =
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
              .count();
      std::printf("%-32s %8zu bytes main, %zu groups, %s, %.0f ms\n",
                  qc.filename().string().c_str(), a.main.size(), a.groups.size(),
                  a.textures.empty() ? "embedded textures" : "T.mdl", ms);
    } catch (const std::exception& e) {
      ADD_FAILURE() << e.what();
    }
  }
}

// The assimp test models were compiled by Valve's studiomdl from these very sources: the same
// bones, textures, skin table and triangle and normal counts must come out (vertex counts may
// differ slightly: Valve truncates positions to 0.01 before merging, we keep them).
TEST(CompileCorpus, MatchesValveCompiledReferences) {
  GB_REQUIRE_CORPUS(corpus);
  DiskFileSource disk;
  for (const char* name :
       {"blend_additive", "chrome_sphere", "duplicate_bodyparts", "duplicate_sequences", "man",
        "sequence_transitions", "duplicate_sequence_groups"}) {
    SCOPED_TRACE(name);
    const fs::path dir = corpus / "hl-sources" / (std::string("assimp_") + name) / "models" / name;
    fs::path ref = corpus / "mdl" / "assimp-hl1" / (std::string(name) + ".mdl");
    if (!fs::exists(ref)) ref = corpus / "mdl" / "assimp-hl1" / name / (std::string(name) + ".mdl");
    const Scene scene = read_qc(dir / (std::string(name) + ".qc"));
    CompileOptions options;
    options.source_name = name;
    const compiled::Model ours = compile_model(scene, options);
    const compiled::Model valve = read_mdl(ref, disk);
    // Same bones; the order is build_bone_table's business (printed when it differs).
    std::vector<std::string> ours_names, valve_names;
    for (const auto& b : ours.bones) ours_names.push_back(b.name);
    for (const auto& b : valve.bones) valve_names.push_back(b.name);
    if (ours_names != valve_names) std::printf("%s: bone order differs from Valve's\n", name);
    std::sort(ours_names.begin(), ours_names.end());
    std::sort(valve_names.begin(), valve_names.end());
    EXPECT_EQ(ours_names, valve_names);
    ASSERT_EQ(ours.textures.size(), valve.textures.size());
    for (size_t i = 0; i < ours.textures.size(); ++i) {
      EXPECT_TRUE(equals_ignore_case(ours.textures[i].name, valve.textures[i].name));
      EXPECT_EQ(ours.textures[i].flags, valve.textures[i].flags);
    }
    EXPECT_EQ(ours.skin_families, valve.skin_families);
    ASSERT_EQ(ours.body_parts.size(), valve.body_parts.size());
    for (size_t p = 0; p < ours.body_parts.size(); ++p) {
      ASSERT_EQ(ours.body_parts[p].models.size(), valve.body_parts[p].models.size());
      for (size_t m = 0; m < ours.body_parts[p].models.size(); ++m) {
        const compiled::SubModel& a = ours.body_parts[p].models[m];
        const compiled::SubModel& b = valve.body_parts[p].models[m];
        ASSERT_EQ(a.meshes.size(), b.meshes.size());
        size_t commands_a = 0, commands_b = 0;
        for (size_t k = 0; k < a.meshes.size(); ++k) {
          EXPECT_EQ(a.meshes[k].triangle_count, b.meshes[k].triangle_count);
          EXPECT_EQ(a.meshes[k].normal_count, b.meshes[k].normal_count);
          EXPECT_EQ(a.meshes[k].skin_ref, b.meshes[k].skin_ref);
          commands_a += a.meshes[k].commands.size();
          commands_b += b.meshes[k].commands.size();
        }
        EXPECT_EQ(a.normals.size(), b.normals.size());
        EXPECT_NEAR(double(a.vertices.size()), double(b.vertices.size()),
                    0.02 * double(b.vertices.size()) + 1.0);
        std::printf("%-22s %-14s vertices %4zu (Valve %4zu) normals %4zu (%4zu) commands %3zu "
                    "(%3zu)\n",
                    name, a.name.c_str(), a.vertices.size(), b.vertices.size(), a.normals.size(),
                    b.normals.size(), commands_a, commands_b);
      }
    }
  }
}

} // namespace
} // namespace gb

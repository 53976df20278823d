#include "tests/convert_to_hl/convert_support.h"

#include "cli/load_scene.h"
#include "core/engine_limits.h"
#include "core/file_source.h"
#include "core/math.h"
#include "exporters/mdl/mdl_compiler.h"
#include "formats/mdl/mdl_layout.h"
#include "formats/mdl/pose.h"
#include "importers/mdl/mdl_reader.h"
#include "tests/pose/source_pose.h"
#include "tests/support/mdl_assimp_check.h"

#include <algorithm>
#include <limits>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

namespace gb::test {

namespace fs = std::filesystem;

Conversion convert_to_mdl(const fs::path& input, const fs::path& out_dir,
                          const GoldsrcOptions& options) {
  Conversion c;
  c.source = cli::load_scene(input);
  c.prepared = c.source;
  GoldsrcOptions with_source = options;
  with_source.source = input.string();
  c.report = prepare_for_goldsrc(c.prepared, with_source);
  CompileOptions compile;
  compile.source_name = input.string();
  c.mdl = out_dir / (input.stem().string() + ".mdl");
  fs::create_directories(out_dir);
  write_model_files(serialize_model(compile_model(c.prepared, compile)), c.mdl);
  DiskFileSource disk;
  c.model = read_mdl(c.mdl, disk);
  return c;
}

namespace {

// A prepared-scene corner: its bone, its bone-local position, and what skins it.
struct Corner {
  int bone = 0;
  glm::vec3 local{0.0f};
  glm::vec3 bind{0.0f};
  std::vector<BoneWeight> weights;
  const Mesh* mesh = nullptr;
};

std::vector<Corner> corners_of(const Scene& scene, const Mesh& mesh) {
  std::vector<glm::mat4> unbind = world_matrices(scene.bones, mesh.bind_pose);
  for (glm::mat4& m : unbind) m = glm::inverse(m);
  std::vector<Corner> corners;
  for (const Triangle& t : mesh.triangles)
    for (const Vertex& v : t.corners) {
      Corner c{v.bone, glm::vec3(unbind[size_t(v.bone)] * glm::vec4(v.position, 1.0f)), v.position,
               v.weights, &mesh};
      if (c.weights.empty()) c.weights = {{v.bone, 1.0f}};
      corners.push_back(std::move(c));
    }
  return corners;
}

const Corner* nearest_corner(const std::vector<Corner>& corners, int bone, const glm::vec3& local) {
  const Corner* best = nullptr;
  float best_distance = 0.05f;
  for (const Corner& c : corners) {
    if (c.bone != bone) continue;
    const float d = glm::distance(c.local, local);
    if (d <= best_distance) best = &c, best_distance = d;
  }
  return best;
}

glm::vec3 skinned(const Scene& scene, const Corner& corner, const std::vector<glm::mat4>& bones) {
  const std::vector<glm::mat4> bind = world_matrices(scene.bones, corner.mesh->bind_pose);
  glm::vec3 sum(0.0f);
  for (const BoneWeight& w : corner.weights)
    sum += w.weight * glm::vec3(bones[size_t(w.bone)] * glm::inverse(bind[size_t(w.bone)]) *
                                glm::vec4(corner.bind, 1.0f));
  return sum;
}

} // namespace

SkinningComparison compare_with_source_skinning(const Conversion& c) {
  SkinningComparison result;
  const Scene& scene = c.prepared;
  const compiled::Model& model = c.model;
  if (model.body_parts.size() != scene.game.body_parts.size() ||
      model.sequences.size() != scene.game.sequences.size()) {
    result.problems.push_back("body part or sequence count differs");
    return result;
  }
  double sum = 0.0;
  for (size_t p = 0; p < model.body_parts.size(); ++p) {
    const compiled::SubModel& sub = model.body_parts[p].models[0];
    const Mesh& mesh = scene.meshes[size_t(scene.game.body_parts[p].models[0].mesh)];
    const std::vector<Corner> corners = corners_of(scene, mesh);
    std::vector<const Corner*> match(sub.vertices.size());
    for (size_t v = 0; v < sub.vertices.size(); ++v) {
      const int bone = find_bone(scene, model.bones[sub.vertex_bones[v]].name);
      match[v] = bone < 0 ? nullptr : nearest_corner(corners, bone, sub.vertices[v]);
      if (!match[v])
        result.problems.push_back(sub.name + ": vertex " + std::to_string(v) +
                                  " has no source corner");
    }
    for (size_t s = 0; s < model.sequences.size(); ++s) {
      const int frames = model.sequences[s].frame_count;
      for (int frame : {0, frames / 2, frames - 1}) {
        const std::vector<glm::mat4> engine =
            mdl::bone_matrices(model, mdl::sequence_pose(model, int(s), 0, frame));
        const std::vector<glm::mat4> source =
            source_bone_matrices(scene, scene.game.sequences[s], 0, frame, 1.0f);
        const std::vector<glm::vec3> posed = mdl::posed_vertices(sub, engine);
        for (size_t v = 0; v < posed.size(); ++v) {
          if (!match[v]) continue;
          const double e = glm::distance(posed[v], skinned(scene, *match[v], source));
          sum += e;
          result.max = std::max(result.max, e);
          ++result.samples;
        }
      }
    }
  }
  result.mean = result.samples ? sum / double(result.samples) : 0.0;
  return result;
}

static bool power_of_two(int n) {
  return n > 0 && (n & (n - 1)) == 0;
}

void check_game_ready(const Conversion& c, int max_texture) {
  EXPECT_LE(c.model.bones.size(), size_t(kGoldsrcLimits.bones));
  EXPECT_LE(c.model.bones.size(), c.prepared.bones.size());
  for (const compiled::Texture& t : c.model.textures) {
    EXPECT_TRUE(power_of_two(t.width) && power_of_two(t.height))
        << t.name << " " << t.width << "x" << t.height;
    EXPECT_LE(std::max(t.width, t.height), max_texture) << t.name;
  }
  for (const compiled::BodyPart& part : c.model.body_parts)
    for (const compiled::SubModel& sub : part.models)
      EXPECT_LE(sub.vertices.size(), size_t(kGoldsrcLimits.vertices)) << sub.name;
  const size_t animations = std::max<size_t>(1, c.source.animations.size());
  ASSERT_EQ(c.model.sequences.size(), animations);
  for (size_t s = 0; s < c.source.animations.size(); ++s)
    EXPECT_EQ(c.model.sequences[s].frame_count, c.source.animations[s].frame_count())
        << c.model.sequences[s].name;
  check_with_assimp(c.mdl, c.model);
}

} // namespace gb::test

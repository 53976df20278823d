#include "tests/pose/model_vs_source.h"

#include "formats/mdl/pose.h"
#include "tests/pose/source_pose.h"

#include <algorithm>
#include <limits>

namespace gb::test {

namespace {

// The source corner each compiled vertex came from: same bone name, nearest local position.
struct VertexMatch {
  int scene_bone = -1;
  glm::vec3 source_local{0.0f};
};

std::vector<VertexMatch> match_vertices(const compiled::Model& model, const compiled::SubModel& sub,
                                        const std::vector<SourceCorner>& corners,
                                        PoseComparison& result) {
  std::vector<VertexMatch> matches(sub.vertices.size());
  for (size_t v = 0; v < sub.vertices.size(); ++v) {
    const std::string& bone = model.bones[sub.vertex_bones[v]].name;
    float best = std::numeric_limits<float>::max();
    for (const SourceCorner& corner : corners) {
      if (corner.bone != bone) continue;
      float d = glm::distance(corner.local, sub.vertices[v]);
      if (d < best) {
        best = d;
        matches[v] = {corner.scene_bone, corner.local};
      }
    }
    if (matches[v].scene_bone < 0 || best > 0.05f)
      result.problems.push_back(sub.name + ": vertex " + std::to_string(v) + " on bone '" + bone +
                                "' has no source corner within 0.05 units");
  }
  return matches;
}

std::vector<int> frames_to_compare(int count) {
  std::vector<int> frames{0, count / 2, count - 1};
  std::sort(frames.begin(), frames.end());
  frames.erase(std::unique(frames.begin(), frames.end()), frames.end());
  return frames;
}

void compare_frame(const compiled::Model& model, const Scene& scene, int s, int blend, int frame,
                   const std::vector<std::vector<VertexMatch>>& matches, PoseComparison& result) {
  const Sequence& sequence = scene.game.sequences[size_t(s)];
  std::vector<glm::mat4> compiled_bones =
      mdl::bone_matrices(model, mdl::sequence_pose(model, s, blend, frame));
  size_t m = 0;
  for (size_t p = 0; p < model.body_parts.size(); ++p) {
    for (size_t j = 0; j < model.body_parts[p].models.size(); ++j, ++m) {
      const compiled::SubModel& sub = model.body_parts[p].models[j];
      const float scale = scene.game.body_parts[p].models[j].scale;
      std::vector<glm::mat4> source_bones =
          source_bone_matrices(scene, sequence, blend, frame, scale);
      std::vector<glm::vec3> posed = mdl::posed_vertices(sub, compiled_bones);
      for (size_t v = 0; v < posed.size(); ++v) {
        const VertexMatch& match = matches[m][v];
        if (match.scene_bone < 0) continue;
        glm::vec3 expected =
            glm::vec3(source_bones[size_t(match.scene_bone)] * glm::vec4(match.source_local, 1.0f));
        result.max_error = std::max(result.max_error, double(glm::distance(expected, posed[v])));
      }
    }
  }
  ++result.frames;
}

} // namespace

PoseComparison compare_model_to_source(const compiled::Model& model, const Scene& scene) {
  PoseComparison result;
  if (model.body_parts.size() != scene.game.body_parts.size()) {
    result.problems.push_back("body part count differs");
    return result;
  }
  std::vector<std::vector<VertexMatch>> matches;
  for (size_t p = 0; p < model.body_parts.size(); ++p) {
    if (model.body_parts[p].models.size() != scene.game.body_parts[p].models.size()) {
      result.problems.push_back("model count of body part " + std::to_string(p) + " differs");
      return result;
    }
    for (size_t j = 0; j < model.body_parts[p].models.size(); ++j) {
      const compiled::SubModel& sub = model.body_parts[p].models[j];
      matches.push_back(match_vertices(
          model, sub, source_corners(scene, scene.game.body_parts[p].models[j]), result));
      result.vertices += sub.vertices.size();
    }
  }
  if (model.sequences.size() != scene.game.sequences.size()) {
    result.problems.push_back("sequence count differs");
    return result;
  }
  for (size_t s = 0; s < model.sequences.size(); ++s) {
    const Sequence& sequence = scene.game.sequences[s];
    const int frames = source_frame_count(scene, sequence);
    if (model.sequences[s].frame_count != frames) {
      result.problems.push_back(sequence.name + ": " +
                                std::to_string(model.sequences[s].frame_count) +
                                " frames compiled, sources have " + std::to_string(frames));
      continue;
    }
    for (int blend = 0; blend < int(sequence.blends.size()); ++blend)
      for (int frame : frames_to_compare(frames))
        compare_frame(model, scene, int(s), blend, frame, matches, result);
  }
  return result;
}

} // namespace gb::test

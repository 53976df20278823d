#include "tests/pose/model_vs_model.h"

#include "formats/mdl/pose.h"

#include <algorithm>
#include <limits>

namespace gb::test {

namespace {

// matches[v] = index of the `expected` vertex that `actual` vertex v corresponds to, or -1.
std::vector<int> match_vertices(const compiled::Model& expected, const compiled::SubModel& e,
                                const compiled::Model& actual, const compiled::SubModel& a,
                                PoseComparison& result) {
  std::vector<int> matches(a.vertices.size(), -1);
  for (size_t v = 0; v < a.vertices.size(); ++v) {
    const std::string& bone = actual.bones[a.vertex_bones[v]].name;
    float best = std::numeric_limits<float>::max();
    for (size_t w = 0; w < e.vertices.size(); ++w) {
      if (expected.bones[e.vertex_bones[w]].name != bone) continue;
      float d = glm::distance(e.vertices[w], a.vertices[v]);
      if (d < best) {
        best = d;
        matches[v] = int(w);
      }
    }
    if (matches[v] < 0 || best > 0.05f) {
      result.problems.push_back(a.name + ": vertex " + std::to_string(v) + " on bone '" + bone +
                                "' has no counterpart within 0.05 units");
      matches[v] = -1;
    }
  }
  return matches;
}

} // namespace

PoseComparison compare_models(const compiled::Model& expected, const compiled::Model& actual) {
  PoseComparison result;
  if (expected.body_parts.size() != actual.body_parts.size() ||
      expected.sequences.size() != actual.sequences.size()) {
    result.problems.push_back("body part or sequence counts differ");
    return result;
  }
  std::vector<std::vector<int>> matches;
  for (size_t p = 0; p < actual.body_parts.size(); ++p) {
    if (expected.body_parts[p].models.size() != actual.body_parts[p].models.size()) {
      result.problems.push_back("model count of body part " + std::to_string(p) + " differs");
      return result;
    }
    for (size_t j = 0; j < actual.body_parts[p].models.size(); ++j) {
      matches.push_back(match_vertices(expected, expected.body_parts[p].models[j], actual,
                                       actual.body_parts[p].models[j], result));
      result.vertices += actual.body_parts[p].models[j].vertices.size();
    }
  }
  for (size_t s = 0; s < actual.sequences.size(); ++s) {
    const int frames = actual.sequences[s].frame_count;
    if (expected.sequences[s].frame_count != frames ||
        expected.sequences[s].blends.size() != actual.sequences[s].blends.size()) {
      result.problems.push_back(actual.sequences[s].name + ": frame or blend count differs");
      continue;
    }
    std::vector<int> picks{0, frames / 2, frames - 1};
    picks.erase(std::unique(picks.begin(), picks.end()), picks.end());
    for (int blend = 0; blend < int(actual.sequences[s].blends.size()); ++blend) {
      for (int frame : picks) {
        auto e_bones =
            mdl::bone_matrices(expected, mdl::sequence_pose(expected, int(s), blend, frame));
        auto a_bones = mdl::bone_matrices(actual, mdl::sequence_pose(actual, int(s), blend, frame));
        size_t m = 0;
        for (size_t p = 0; p < actual.body_parts.size(); ++p) {
          for (size_t j = 0; j < actual.body_parts[p].models.size(); ++j, ++m) {
            auto e_posed = mdl::posed_vertices(expected.body_parts[p].models[j], e_bones);
            auto a_posed = mdl::posed_vertices(actual.body_parts[p].models[j], a_bones);
            for (size_t v = 0; v < a_posed.size(); ++v)
              if (matches[m][v] >= 0)
                result.max_error =
                    std::max(result.max_error,
                             double(glm::distance(e_posed[size_t(matches[m][v])], a_posed[v])));
          }
        }
        ++result.frames;
      }
    }
  }
  return result;
}

} // namespace gb::test

#include "core/rigging/helper_groups.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

#include <glm/gtc/quaternion.hpp>

namespace gb {
namespace {

// (bind, lower joint, higher joint, multiple of the step the lower joint's share rounds to).
using GroupKey = std::tuple<int, int, int, long>;

// The key of a point's group, or false when the point has no helper.
bool group_key(const SkinPoint& point, float step, GroupKey* key) {
  if (point.weights.size() < 2) return false;
  std::vector<BoneWeight> w = point.weights;
  std::partial_sort(w.begin(), w.begin() + 2, w.end(),
                    [](const BoneWeight& a, const BoneWeight& b) {
                      return a.weight != b.weight ? a.weight > b.weight : a.bone < b.bone;
                    });
  const BoneWeight& low = w[0].bone < w[1].bone ? w[0] : w[1];
  const BoneWeight& high = w[0].bone < w[1].bone ? w[1] : w[0];
  const double share = double(low.weight) / (double(low.weight) + double(high.weight));
  const long multiple = std::lround(share / step);
  const double rounded = double(multiple) * step;
  if (rounded <= 1e-6 || rounded >= 1.0 - 1e-6) return false;
  *key = {point.bind, low.bone, high.bone, multiple};
  return true;
}

HelperGroup make_group(const GroupKey& key, float step) {
  const auto [bind, low, high, multiple] = key;
  const float low_share = float(multiple) * step;
  HelperGroup group;
  group.bind = bind;
  group.parent = low_share >= 0.5f ? low : high;
  group.other = low_share >= 0.5f ? high : low;
  group.parent_share = std::max(low_share, 1.0f - low_share);
  return group;
}

void place_group(const SkinSamples& samples, HelperGroup& group) {
  glm::dvec3 sum(0.0);
  for (size_t p : group.points) sum += glm::dvec3(samples.points.points[p].position);
  group.centre = glm::vec3(sum / double(group.points.size()));
  const SkinTransforms& skin = samples.skins[size_t(group.bind)];
  for (size_t f = 0; f < samples.frame_count; ++f)
    group.world.push_back(helper_world(skin.frame(f)[size_t(group.parent)],
                                       skin.frame(f)[size_t(group.other)], group.parent_share,
                                       group.centre));
}

// Points per (bind, lower joint, higher joint) for every pair of their influences.
using PairKey = std::tuple<int, int, int>;
std::map<PairKey, std::vector<size_t>> points_by_pair(const SkinSamples& samples) {
  std::map<PairKey, std::vector<size_t>> pairs;
  for (size_t p = 0; p < samples.points.points.size(); ++p) {
    const SkinPoint& point = samples.points.points[p];
    for (size_t i = 0; i < point.weights.size(); ++i)
      for (size_t j = i + 1; j < point.weights.size(); ++j) {
        const int a = point.weights[i].bone, b = point.weights[j].bone;
        pairs[{point.bind, std::min(a, b), std::max(a, b)}].push_back(p);
      }
  }
  return pairs;
}

void measure_group(const SkinSamples& samples, HelperGroup& group) {
  for (size_t p : group.candidates) {
    const glm::vec4 offset(samples.points.points[p].position - group.centre, 1.0f);
    group.squared_errors.push_back(squared_distance_sum(group.world.data(), 1, offset,
                                                        samples.source_of(p), samples.frame_count));
  }
}

} // namespace

glm::mat4 helper_world(const glm::mat4& parent, const glm::mat4& other, float parent_share,
                       const glm::vec3& centre) {
  const glm::quat a = glm::quat_cast(glm::mat3(parent));
  glm::quat b = glm::quat_cast(glm::mat3(other));
  if (glm::dot(a, b) < 0.0f) b = -b; // the short way round
  const glm::quat rotation = glm::normalize(glm::slerp(a, b, 1.0f - parent_share));
  const glm::vec3 position = parent_share * glm::vec3(parent * glm::vec4(centre, 1.0f)) +
                             (1.0f - parent_share) * glm::vec3(other * glm::vec4(centre, 1.0f));
  glm::mat4 world = glm::mat4_cast(rotation);
  world[3] = glm::vec4(position, 1.0f);
  return world;
}

std::vector<HelperGroup> helper_groups(const SkinSamples& samples, float step) {
  std::map<GroupKey, HelperGroup> groups;
  for (size_t p = 0; p < samples.points.points.size(); ++p) {
    GroupKey key;
    if (!group_key(samples.points.points[p], step, &key)) continue;
    auto it = groups.find(key);
    if (it == groups.end()) it = groups.emplace(key, make_group(key, step)).first;
    it->second.points.push_back(p);
  }
  const std::map<PairKey, std::vector<size_t>> pairs = points_by_pair(samples);
  std::vector<HelperGroup> out;
  out.reserve(groups.size());
  for (auto& [key, group] : groups) {
    group.candidates = pairs.at({std::get<0>(key), std::get<1>(key), std::get<2>(key)});
    place_group(samples, group);
    measure_group(samples, group);
    out.push_back(std::move(group));
  }
  return out;
}

} // namespace gb

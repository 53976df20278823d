#include "core/submodel_counts.h"

#include <cmath>

namespace gb {

BoneFrames bone_frames(const std::vector<glm::mat4>& world) {
  BoneFrames frames;
  for (const glm::mat4& m : world) {
    frames.inverse_rotation.push_back(glm::transpose(glm::mat3(m)));
    frames.origin.push_back(glm::vec3(m[3]));
  }
  return frames;
}

size_t VertexPool::CellHash::operator()(const Cell& c) const {
  uint64_t h = uint64_t(c.bone) * 0x9E3779B97F4A7C15ull;
  for (int64_t v : {c.x, c.y, c.z}) h = (h ^ uint64_t(v)) * 0x100000001B3ull;
  return size_t(h ^ (h >> 29));
}

VertexPool::Cell VertexPool::cell(int bone, const glm::vec3& p) {
  auto q = [](float v) { return int64_t(std::floor(double(v) / kVertexMergeDistance)); };
  return {bone, q(p.x), q(p.y), q(p.z)};
}

// A spatial hash of cells one merge distance wide keeps this linear in the corner count.
int VertexPool::add(int bone, const glm::vec3& p) {
  auto close = [&](const glm::vec3& a) {
    return std::fabs(a.x - p.x) <= kVertexMergeDistance &&
           std::fabs(a.y - p.y) <= kVertexMergeDistance &&
           std::fabs(a.z - p.z) <= kVertexMergeDistance;
  };
  const Cell home = cell(bone, p);
  int found = -1;
  for (int dx = -1; dx <= 1; ++dx)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dz = -1; dz <= 1; ++dz) {
        auto it = cells_.find({bone, home.x + dx, home.y + dy, home.z + dz});
        if (it == cells_.end()) continue;
        for (int i : it->second)
          if ((found < 0 || i < found) && close(positions_[size_t(i)])) found = i;
      }
  if (found >= 0) return found;
  positions_.push_back(p);
  bones_.push_back(bone);
  cells_[home].push_back(int(positions_.size()) - 1);
  return int(positions_.size()) - 1;
}

void VertexPool::truncate(size_t count) {
  while (positions_.size() > count) {
    auto it = cells_.find(cell(bones_.back(), positions_.back()));
    it->second.pop_back(); // the newest vertex is the last of its cell
    if (it->second.empty()) cells_.erase(it);
    positions_.pop_back();
    bones_.pop_back();
  }
}

NormalPool::NormalPool(float merge_degrees)
    : min_dot_(float(std::cos(double(merge_degrees) * 3.14159265358979323846 / 180.0))) {}

int NormalPool::add(int bone, const glm::vec3& n) {
  std::vector<int>& list = by_bone_[bone];
  for (int i : list)
    if (glm::dot(normals_[size_t(i)], n) > min_dot_) return i; // the first kept unchanged
  normals_.push_back(n);
  bones_.push_back(bone);
  list.push_back(int(normals_.size()) - 1);
  return int(normals_.size()) - 1;
}

void NormalPool::truncate(size_t count) {
  while (normals_.size() > count) {
    by_bone_[bones_.back()].pop_back();
    normals_.pop_back();
    bones_.pop_back();
  }
}

glm::vec3 unit_normal(const glm::vec3& normal) {
  const float len = glm::length(normal);
  return len > 1e-12f ? normal / len : glm::vec3(0.0f, 0.0f, 1.0f);
}

bool SubmodelCounter::add_within(int mesh, const Corner (&corners)[3], size_t max_vertices,
                                 size_t max_normals) {
  NormalPool& normals = normals_.try_emplace(mesh, normal_merge_degrees_).first->second;
  const size_t vertices_before = vertices_.size(), normals_before = normals.size();
  for (const Corner& c : corners) {
    vertices_.add(c.bone, c.position);
    normals.add(c.bone, c.normal);
  }
  const size_t normal_count = normal_count_ + normals.size() - normals_before;
  if (vertices_.size() > max_vertices || normal_count > max_normals) {
    vertices_.truncate(vertices_before);
    normals.truncate(normals_before);
    return false;
  }
  normal_count_ = normal_count;
  return true;
}

} // namespace gb

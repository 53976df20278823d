// How a submodel's vertices and normals are counted against the engine's limits
// (engine_limits.h): one rule, used by core when it fits meshes into body parts and by the
// compiler when it stores them, so a submodel core made always passes the compiler's check.
//
// Vertices are counted in bone-local space per bone, a corner merging into the first earlier
// vertex of the same bone whose every coordinate lies within kVertexMergeDistance (what the
// compiler stores: exporters/mdl/geometry.cpp says why 0.001). Normals are counted per mesh
// (one mesh per texture; a normal shared by two textures counts twice, as the engine stores
// it) and per bone, a normal merging into the first earlier one less than the normal-merge angle
// (-a, 2 degrees) away; the submodel's count is the sum over its meshes.
#pragma once

#include <glm/glm.hpp>

#include <cstddef>
#include <cstdint>
#include <map>
#include <unordered_map>
#include <vector>

namespace gb {

inline constexpr float kVertexMergeDistance = 0.001f; // per coordinate, bone-local units
inline constexpr float kDefaultNormalMergeDegrees = 2.0f;

// Bone-local frames of a pose (world matrices of the bones): p_local = inverse * (p - origin).
struct BoneFrames {
  std::vector<glm::mat3> inverse_rotation;
  std::vector<glm::vec3> origin;
};
BoneFrames bone_frames(const std::vector<glm::mat4>& world);

// Unique vertices of a submodel. add() returns the index of the vertex `position` merged into.
class VertexPool {
public:
  int add(int bone, const glm::vec3& position);
  size_t size() const { return positions_.size(); }
  const std::vector<glm::vec3>& positions() const { return positions_; }
  const std::vector<int>& bones() const { return bones_; }
  void truncate(size_t count); // forgets the vertices added after the first `count`

private:
  struct Cell {
    int bone;
    int64_t x, y, z;
    bool operator==(const Cell&) const = default;
  };
  struct CellHash {
    size_t operator()(const Cell& c) const;
  };
  static Cell cell(int bone, const glm::vec3& p);

  std::vector<glm::vec3> positions_;
  std::vector<int> bones_;
  std::unordered_map<Cell, std::vector<int>, CellHash> cells_;
};

// Unique normals of one mesh (one texture). add() takes a unit normal and returns its index.
class NormalPool {
public:
  explicit NormalPool(float merge_degrees = kDefaultNormalMergeDegrees);
  int add(int bone, const glm::vec3& normal);
  size_t size() const { return normals_.size(); }
  const std::vector<glm::vec3>& normals() const { return normals_; }
  const std::vector<int>& bones() const { return bones_; }
  void truncate(size_t count);

private:
  float min_dot_;
  std::vector<glm::vec3> normals_;
  std::vector<int> bones_;
  std::map<int, std::vector<int>> by_bone_;
};

// A normal in bone-local space as the compiler stores it: unit length, +Z when degenerate.
glm::vec3 unit_normal(const glm::vec3& normal);

// The counts of a growing submodel, the unit core's fitting adds triangles in.
class SubmodelCounter {
public:
  struct Corner {
    int bone;
    glm::vec3 position; // bone-local
    glm::vec3 normal;   // bone-local, unit (unit_normal)
  };
  explicit SubmodelCounter(float normal_merge_degrees = kDefaultNormalMergeDegrees)
      : normal_merge_degrees_(normal_merge_degrees) {}

  // Adds a triangle of mesh `mesh` (a texture, or a material standing for one) when the
  // submodel then holds at most `max_vertices` vertices and `max_normals` normals; otherwise
  // leaves the counts as they were and returns false.
  bool add_within(int mesh, const Corner (&corners)[3], size_t max_vertices, size_t max_normals);
  size_t vertices() const { return vertices_.size(); }
  size_t normals() const { return normal_count_; }

private:
  float normal_merge_degrees_;
  VertexPool vertices_;
  std::map<int, NormalPool> normals_;
  size_t normal_count_ = 0;
};

} // namespace gb

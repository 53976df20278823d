// Strip and fan generation for one mesh (studiomdl-behaviour.md §14), implemented from the
// description: neighbours across reversed edges, strips and fans grown from every start corner,
// greedy choice of the longest candidate. Two deliberate differences from Valve's tool, both
// only affecting which valid commands are chosen, never their correctness:
//  - an edge is linked only if it is still free on both sides (Valve does not check the second
//    triangle's edge; that only matters for non-manifold meshes);
//  - a candidate stops growing at kMaxStripLength corners instead of being thrown away, so long
//    strips on dense grids are cut, not lost.
#include "exporters/mdl/geometry_steps.h"
#include "formats/mdl/mdl_layout.h"

#include <cstdint>
#include <limits>

namespace gb::compile {
namespace {

struct Link {
  int triangle = -1; // neighbour across this edge, -1 = none
  int edge = 0;      // the neighbour's edge index
};

using Links = std::vector<std::array<Link, 3>>;

// Edge e of a triangle runs from corner e to corner e+1.
Links find_neighbours(const std::vector<StoredTriangle>& tris) {
  Links links(tris.size());
  for (size_t i = 0; i < tris.size(); ++i) {
    for (int e = 0; e < 3; ++e) {
      if (links[i][e].triangle >= 0) continue;
      const Corner& from = tris[i][e];
      const Corner& to = tris[i][(e + 1) % 3];
      for (size_t j = i + 1; j < tris.size() && links[i][e].triangle < 0; ++j) {
        for (int k = 0; k < 3; ++k) {
          if (links[j][k].triangle >= 0) continue;
          if (same_corner(tris[j][k], to) && same_corner(tris[j][(k + 1) % 3], from)) {
            links[i][e] = {int(j), k};
            links[j][k] = {int(i), e};
            break;
          }
        }
      }
    }
  }
  return links;
}

struct Candidate {
  bool fan = false;
  std::vector<Corner> corners;
  std::vector<int> triangles;
};

class StripBuilder {
public:
  StripBuilder(const std::vector<StoredTriangle>& tris)
      : tris_(tris), links_(find_neighbours(tris)), used_(tris.size(), 0), stamp_(tris.size(), 0) {}

  // Grows a strip (fan = false) or fan from corner v of triangle t.
  Candidate grow(int t, int v, bool fan) {
    ++current_stamp_;
    Candidate c;
    c.fan = fan;
    for (int i = 0; i < 3; ++i) c.corners.push_back(tris_[t][(v + i) % 3]);
    take(c, t);
    while (int(c.corners.size()) < mdl::kMaxStripLength) {
      // Strips alternate between crossing (v+1 -> v+2) and (v+2 -> v); fans always cross the
      // edge that ends at the centre corner.
      const bool odd = c.corners.size() % 2 == 1;
      const int edge = (!fan && odd) ? (v + 1) % 3 : (v + 2) % 3;
      const Link next = links_[t][edge];
      if (next.triangle < 0 || !free(next.triangle)) break;
      t = next.triangle;
      v = next.edge;
      c.corners.push_back(tris_[t][(v + 2) % 3]);
      take(c, t);
    }
    return c;
  }

  std::vector<compiled::TriangleCommand> run() {
    std::vector<compiled::TriangleCommand> out;
    // Candidate lengths only shrink as triangles get used, so the last length seen from a
    // triangle bounds every later one: triangles that cannot beat the best are skipped.
    std::vector<int> bound(tris_.size(), std::numeric_limits<int>::max());
    size_t first = 0;
    while (true) {
      while (first < tris_.size() && used_[first]) ++first;
      if (first == tris_.size()) break;
      Candidate best;
      for (size_t t = first; t < tris_.size(); ++t) {
        if (used_[t] || bound[t] <= int(best.corners.size())) continue;
        int longest = 0;
        for (int kind = 0; kind < 6; ++kind) {
          Candidate c = grow(int(t), kind % 3, kind >= 3);
          longest = std::max(longest, int(c.corners.size()));
          if (c.corners.size() > best.corners.size()) best = std::move(c);
        }
        bound[t] = longest;
        if (int(best.corners.size()) >= mdl::kMaxStripLength) break;
      }
      for (int t : best.triangles) used_[size_t(t)] = 1;
      out.push_back({best.fan, std::move(best.corners)});
    }
    return out;
  }

private:
  bool free(int t) const { return !used_[size_t(t)] && stamp_[size_t(t)] != current_stamp_; }
  void take(Candidate& c, int t) {
    stamp_[size_t(t)] = current_stamp_;
    c.triangles.push_back(t);
  }

  const std::vector<StoredTriangle>& tris_;
  Links links_;
  std::vector<uint8_t> used_;
  std::vector<uint32_t> stamp_;
  uint32_t current_stamp_ = 0;
};

} // namespace

std::vector<compiled::TriangleCommand> build_strips(const std::vector<StoredTriangle>& triangles) {
  if (triangles.empty()) return {};
  return StripBuilder(triangles).run();
}

} // namespace gb::compile

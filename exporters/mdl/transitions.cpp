// Transition table (studiomdl-behaviour.md §12, mdl-v10.md §8). Valve's rules are kept on
// purpose so that tables match Valve-compiled models byte for byte: the node count is the
// largest *entry* node (routes into exit-only nodes beyond it are dropped), a node's route to
// itself is never filled, node N is never tried as an intermediate step, and the routes a pass
// finds are used only from the next pass on.
#include "core/engine_limits.h"
#include "core/error.h"
#include "exporters/mdl/sequence_steps.h"
#include "formats/mdl/mdl_layout.h"

#include <algorithm>

namespace gb::compile {
namespace {

// 1-based square table with room for every node a sequence names.
struct Routes {
  int size = 0;
  std::vector<uint8_t> next;
  uint8_t& at(int from, int to) { return next[size_t(from) * size_t(size + 1) + size_t(to)]; }
};

void add_direct_routes(const std::vector<compiled::Sequence>& sequences, Routes& routes) {
  for (const compiled::Sequence& sequence : sequences) {
    const int entry = sequence.entry_node, exit = sequence.exit_node;
    if (entry == exit || entry <= 0 || exit <= 0) continue;
    routes.at(entry, exit) = uint8_t(exit);
    if (sequence.node_flags & mdl::kNodeReversible) routes.at(exit, entry) = uint8_t(entry);
  }
}

// One pass, as Valve's studiomdl fills it: each pair i != j without a route takes the first hop
// toward the first intermediate k (1..nodes-1, never node `nodes`) that i reaches and that
// reaches j. Only routes known before the pass count; the routes found take effect when the
// pass ends, so a route of n steps is found in pass n - 1.
bool add_indirect_routes(Routes& routes, int nodes) {
  struct Found {
    int from, to;
    uint8_t hop;
  };
  std::vector<Found> found;
  for (int i = 1; i <= nodes; ++i)
    for (int j = 1; j <= nodes; ++j) {
      if (i == j || routes.at(i, j) != 0) continue;
      for (int k = 1; k < nodes; ++k)
        if (routes.at(i, k) != 0 && routes.at(k, j) != 0) {
          found.push_back({i, j, routes.at(i, k)});
          break;
        }
    }
  for (const Found& route : found) routes.at(route.from, route.to) = route.hop;
  return !found.empty();
}

} // namespace

void build_transition_table(compiled::Model& model) {
  int nodes = 0, largest = 0;
  for (const compiled::Sequence& sequence : model.sequences) {
    nodes = std::max(nodes, sequence.entry_node);
    largest = std::max({largest, sequence.entry_node, sequence.exit_node});
  }
  if (largest > kGoldsrcLimits.transition_nodes)
    fail_in_file(model.name, "a sequence uses transition node " + std::to_string(largest) +
                                 ", the engine allows " +
                                 std::to_string(kGoldsrcLimits.transition_nodes) +
                                 ": renumber the nodes");
  Routes routes;
  routes.size = largest;
  routes.next.assign(size_t(largest + 1) * size_t(largest + 1), 0);
  add_direct_routes(model.sequences, routes);
  while (add_indirect_routes(routes, nodes)) {
  }
  model.transition_nodes = nodes;
  model.transitions.assign(size_t(nodes) * size_t(nodes), 0);
  for (int i = 1; i <= nodes; ++i)
    for (int j = 1; j <= nodes; ++j)
      model.transitions[size_t(i - 1) * size_t(nodes) + size_t(j - 1)] = routes.at(i, j);
}

} // namespace gb::compile

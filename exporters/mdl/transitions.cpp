// Transition table (studiomdl-behaviour.md §12, mdl-v10.md §8). Valve's two quirks are kept on
// purpose so that tables match Valve-compiled models byte for byte: the node count is the
// largest *entry* node (routes into exit-only nodes beyond it are dropped), and node N is never
// tried as an intermediate step.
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

// One pass: each pair without a route takes the first hop toward the first intermediate k
// (1..nodes-1) that it reaches and that reaches the target. Updates are seen at once.
bool add_indirect_routes(Routes& routes, int nodes) {
  bool changed = false;
  for (int i = 1; i <= nodes; ++i)
    for (int j = 1; j <= nodes; ++j) {
      if (routes.at(i, j) != 0) continue;
      for (int k = 1; k < nodes; ++k)
        if (routes.at(i, k) != 0 && routes.at(k, j) != 0) {
          routes.at(i, j) = routes.at(i, k);
          changed = true;
          break;
        }
    }
  return changed;
}

} // namespace

void build_transition_table(compiled::Model& model) {
  int nodes = 0, largest = 0;
  for (const compiled::Sequence& sequence : model.sequences) {
    nodes = std::max(nodes, sequence.entry_node);
    largest = std::max({largest, sequence.entry_node, sequence.exit_node});
  }
  if (largest > mdl::kMaxTransitionNodes)
    fail_in_file(model.name, "a sequence uses transition node " + std::to_string(largest) +
                                 ", the engine allows " + std::to_string(mdl::kMaxTransitionNodes) +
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

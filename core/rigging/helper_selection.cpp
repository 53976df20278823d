#include "core/rigging/helper_selection.h"

#include <algorithm>

namespace gb {
namespace {

double gain_of(const HelperGroup& group, const std::vector<double>& current) {
  double gain = 0.0;
  for (size_t i = 0; i < group.candidates.size(); ++i)
    gain += std::max(0.0, current[group.candidates[i]] - group.squared_errors[i]);
  return gain;
}

// Index of the group with the largest gain (the first of equal ones), -1 when none gains.
int best_group(const std::vector<HelperGroup>& groups, const std::vector<uint8_t>& taken,
               const std::vector<double>& current) {
  int best = -1;
  double best_gain = 0.0;
  for (size_t g = 0; g < groups.size(); ++g) {
    if (taken[g]) continue;
    const double gain = gain_of(groups[g], current);
    if (gain > best_gain) best = int(g), best_gain = gain;
  }
  return best;
}

// Keeps only the groups some point still uses, renumbering point_helper.
void drop_unused(HelperSelection& selection) {
  std::vector<int> renumber(selection.groups.size(), -1);
  for (int h : selection.point_helper)
    if (h >= 0) renumber[size_t(h)] = 0;
  std::vector<const HelperGroup*> kept;
  for (size_t h = 0; h < renumber.size(); ++h)
    if (renumber[h] == 0) {
      renumber[h] = int(kept.size());
      kept.push_back(selection.groups[h]);
    }
  for (int& h : selection.point_helper)
    if (h >= 0) h = renumber[size_t(h)];
  selection.groups = std::move(kept);
}

} // namespace

HelperSelection select_helpers(const std::vector<HelperGroup>& groups,
                               const std::vector<BoneChoice>& best, int budget) {
  HelperSelection selection;
  selection.point_helper.assign(best.size(), -1);
  std::vector<double> current(best.size());
  for (size_t p = 0; p < best.size(); ++p) current[p] = best[p].squared_error;
  std::vector<uint8_t> taken(groups.size(), 0);
  while (int(selection.groups.size()) < budget) {
    const int g = best_group(groups, taken, current);
    if (g < 0) break;
    taken[size_t(g)] = 1;
    const HelperGroup& group = groups[size_t(g)];
    for (size_t i = 0; i < group.candidates.size(); ++i) {
      const size_t p = group.candidates[i];
      if (group.squared_errors[i] >= current[p]) continue;
      current[p] = group.squared_errors[i];
      selection.point_helper[p] = int(selection.groups.size());
    }
    selection.groups.push_back(&group);
  }
  drop_unused(selection);
  return selection;
}

} // namespace gb

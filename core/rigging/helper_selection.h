// Which helper groups get a bone within the budget, and which points bind to them. Greedy: a
// helper's gain is the squared error it removes from the points it serves better than their
// current bone (their MinError bone, or a helper chosen before); the helper with the largest
// gain is kept, the points move, and the gains are taken again, until the budget is spent or
// no helper removes anything. A helper left serving no point (all taken by later ones) is
// dropped.
#pragma once

#include "core/rigging/bone_choice.h"
#include "core/rigging/helper_groups.h"

#include <vector>

namespace gb {

struct HelperSelection {
  std::vector<const HelperGroup*> groups; // the kept groups, in the order they were chosen
  std::vector<int> point_helper;          // per point: index into `groups`, -1 = its MinError bone
};

HelperSelection select_helpers(const std::vector<HelperGroup>& groups,
                               const std::vector<BoneChoice>& best, int budget);

} // namespace gb

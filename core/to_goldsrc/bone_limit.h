// The engine's bone limit (studiomdl stops at 128 bones, so at most 127 reach a model). First
// bones that carry no vertex, no game data and no needed child are dropped; if that is not
// enough, the bones whose loss costs the least deformation are merged into their parents,
// one at a time, until the skeleton fits. The cost of a merge is the rigid-binding error
// measure: the distance, over the rest pose and the animation frames, between where the
// bone's vertices go under the bone and under its parent, weighted by their weight on it.
#pragma once

#include "core/scene.h"

#include <string>
#include <vector>

namespace gb {

// Drops unused bones (never a root with needed children); one report line per bone.
void drop_unused_bones(Scene& scene, std::vector<std::string>* report);

// Mean and max error (model units) of moving `bone`'s influence onto its parent.
struct MergeCost {
  double mean = 0.0;
  double max = 0.0;
  double total = 0.0; // summed over pairs: what the merge order minimises
};
// Per bone (roots: 0); the mean is over the (vertex, frame) pairs the bone influences.
std::vector<MergeCost> bone_merge_costs(const Scene& scene);

// Merges bones until at most `max_bones` remain; reports each merge with its error. Throws
// gb::Error naming `source` when the roots alone exceed the limit.
void merge_bones_to_limit(Scene& scene, int max_bones, const std::string& source,
                          std::vector<std::string>* report);

} // namespace gb

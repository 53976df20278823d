// Removing a bone from a scene without moving anything that stays: its vertices and weights
// go to its parent, its children are re-parented with their local poses composed with its
// own (rest, every mesh's bind pose, every animation frame), and game data naming it is moved
// to the parent. Used to drop unused bones and to fit the engine's bone limit.
#pragma once

#include "core/scene.h"

#include <string>
#include <vector>

namespace gb {

// Merges `bone` (not a root, unless nothing is bound to it and it has no children) into its
// parent. Lines saying what moved go to `report`.
void merge_bone_into_parent(Scene& scene, int bone, std::vector<std::string>* report);

// Bones that game data names (attachments, hitboxes, hit groups, controllers), ignoring case.
std::vector<uint8_t> bones_named_by_game_data(const Scene& scene);

} // namespace gb

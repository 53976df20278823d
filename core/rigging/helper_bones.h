// Turns chosen helper groups into bones of the scene: appended after every existing bone
// (Bone::helper = true, parented to the group's heavier joint), with a bind pose in every mesh
// and a baked pose at every frame of every animation.
#pragma once

#include "core/rigging/helper_groups.h"

#include <string>
#include <vector>

namespace gb {

// Appends one bone per group (in the given order) and returns their indices. `samples` must
// measure every animation of `scene` (in scene order) over its current bones. Per group:
//  - bind pose: (identity rotation, centre) in its bind space, as a local pose under the parent
//    (the same local pose is given to every mesh; only meshes of the group's bind use it);
//  - Bone::rest and each animation frame: inverse(W_parent) * the group's world matrix there;
//  - every animation gets bone_present = 1 and a pose per frame for it.
std::vector<int> append_helper_bones(Scene& scene, const SkinSamples& samples,
                                     const std::vector<const HelperGroup*>& groups);

// "helper_<parent>_<other>_<percent>", cut to 31 characters (MDL bone names are char[32]) and
// made unique among `taken` (ASCII case ignored) with a "_<n>" suffix.
std::string helper_name(const std::string& parent, const std::string& other, int percent,
                        const std::vector<std::string>& taken);

} // namespace gb

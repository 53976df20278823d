// Scenes and checks shared by the rigging tests.
#pragma once

#include "core/scene.h"

#include <vector>

namespace gb::test {

// A tube of radius 1 along +Z from 0 to 20 over two bones: "upper" at the origin and "lower"
// at z = 10. Weights go linearly from upper to lower between z = 10 - blend and 10 + blend
// (50/50 at the joint); `lower_first` lists the lower bone's weight first. Bind pose = rest
// pose; one animation "bend" turns "lower" from 0 to 90 degrees about X over `frames` frames.
struct BendOptions {
  float blend = 3.0f;
  bool lower_first = false;
  int frames = 10;
};
Scene make_bend_scene(const BendOptions& options = {});

// Appends an animation "bind" with one frame holding mesh `mesh`'s bind pose for every bone
// (all present) and returns its index.
int add_bind_pose_animation(Scene& scene, int mesh = 0);

// Largest distance between a skinned corner's bind position and where its rigid binding puts
// it at frame 0 of `animation` (bones world matrices from the animation, bind matrices from
// each mesh's bind_pose), over mesh `only_mesh` or, when -1, every mesh.
float max_rigid_displacement(const Scene& scene, int animation, int only_mesh = -1);

// Squared distance between `vertex` (of `mesh`) bound rigidly to `bone` and its linear blend
// skinning, summed over the rest pose and every animation frame (written apart from the
// library so that the tests check it against a second implementation).
double squared_error_over_frames(const Scene& scene, const Mesh& mesh, const Vertex& vertex,
                                 int bone);

// `after` starts with `before`'s bones, unchanged (names, parents, rest poses, flags).
bool same_original_bones(const Scene& before, const Scene& after);

} // namespace gb::test

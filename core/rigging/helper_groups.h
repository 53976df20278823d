// Helper-bone candidates (issue #5): the points whose weight is split between two joints,
// grouped per bind pose by that pair and by the weight ratio rounded to a step. Each group's
// helper sits at the group's centre (identity rotation in the bind space) and follows, at every
// frame, the rigid blend of the two joints: their skinning rotations slerped by the ratio and
// the centre as each joint's skinning transform carries it, lerped. At the bind pose both
// skinning transforms are the identity, so the helper is at its bind place and its points do
// not move.
#pragma once

#include "core/rigging/skin_samples.h"

#include <vector>

#include <glm/mat4x4.hpp>

namespace gb {

struct HelperGroup {
  int bind = 0;               // index into SkinPoints::bind_meshes
  int parent = 0;             // the heavier joint of the pair (the lower index at 50/50)
  int other = 0;              // the lighter one
  float parent_share = 0.5f;  // the parent's rounded weight share, in [0.5, 1)
  glm::vec3 centre{0.0f};     // mean bind position of the points
  std::vector<size_t> points; // the group: indices into SkinSamples::points.points
  // Every point of the bind influenced by both joints (the group and its neighbours, e.g. a
  // split the step rounded to 1, or a third influence): each may bind to the helper when it
  // serves it better than the alternatives.
  std::vector<size_t> candidates;
  // Per measured frame: the helper's model-space matrix (blended rotation, blended centre), so
  // a point p binds as world * (p - centre).
  std::vector<glm::mat4> world;
  std::vector<double> squared_errors; // per candidate: squared error bound to the helper, summed
};

// Groups of the points whose two heaviest influences (renormalised) round, in multiples of
// `step`, to a share strictly between 0 and 1; ordered by (bind, lower joint, higher joint,
// share of the lower joint), each group's points in sample order.
std::vector<HelperGroup> helper_groups(const SkinSamples& samples, float step);

// The helper's model-space matrix at a frame where the two joints' skinning transforms are
// `parent` and `other`.
glm::mat4 helper_world(const glm::mat4& parent, const glm::mat4& other, float parent_share,
                       const glm::vec3& centre);

} // namespace gb

// The bone budget: helpers stay within max_bones, and the ones kept are the most useful.
#include "core/rigging/rigid_rebind.h"
#include "tests/rigging/rig_test_scenes.h"

#include <algorithm>
#include <cmath>
#include <set>

#include <gtest/gtest.h>

namespace gb::test {
namespace {

TEST(RiggingBudget, FewerBonesFewerHelpers) {
  Scene unlimited = make_bend_scene();
  const RebindReport all = rebind_rigidly(unlimited, {.max_bones = 128});
  ASSERT_GE(all.helper_bones, 3);
  double previous = 0.0;
  for (int budget = all.helper_bones; budget >= 0; --budget) {
    Scene scene = make_bend_scene();
    const RebindReport report = rebind_rigidly(scene, {.max_bones = 2 + budget});
    EXPECT_LE(report.helper_bones, budget);
    EXPECT_GE(report.helper_bones, std::min(budget, 1));
    EXPECT_LE(scene.bones.size(), size_t(2 + budget));
    EXPECT_GE(report.result.mean, previous - 1e-9) << "a smaller budget cannot do better";
    previous = report.result.mean;
  }
  // No room at all (or a skeleton already over budget): the MinError binding.
  Scene none = make_bend_scene(), min_error = make_bend_scene();
  const RebindReport zero = rebind_rigidly(none, {.max_bones = 1});
  EXPECT_EQ(zero.helper_bones, 0);
  EXPECT_DOUBLE_EQ(zero.result.mean,
                   rebind_rigidly(min_error, {.method = RebindMethod::MinError}).result.mean);
}

// With room for one helper, the one kept is the most useful: computed apart from the library,
// from the unlimited result, as the squared error each helper removes from the vertices it
// serves better than their MinError bone.
TEST(RiggingBudget, KeepsTheMostUsefulHelper) {
  Scene unlimited = make_bend_scene(), min_error = make_bend_scene(), one = make_bend_scene();
  const RebindReport all = rebind_rigidly(unlimited, {.max_bones = 128});
  rebind_rigidly(min_error, {.method = RebindMethod::MinError});
  const RebindReport best = rebind_rigidly(one, {.max_bones = 3});
  ASSERT_EQ(best.helper_bones, 1);
  ASSERT_GE(all.helper_bones, 3);
  const Mesh& mesh = unlimited.meshes[0];
  std::set<std::pair<float, float>> seen; // (ring z, angle) of the tube's distinct vertices
  std::vector<double> gains(size_t(all.helper_bones), 0.0);
  for (size_t t = 0; t < mesh.triangles.size(); ++t)
    for (size_t c = 0; c < 3; ++c) {
      const Vertex& v = mesh.triangles[t].corners[c];
      if (!seen.insert({v.position.z, std::atan2(v.position.y, v.position.x)}).second) continue;
      const int fallback = min_error.meshes[0].triangles[t].corners[c].bone;
      const double own = squared_error_over_frames(unlimited, mesh, v, fallback);
      for (int h = 0; h < all.helper_bones; ++h)
        gains[size_t(h)] +=
            std::max(0.0, own - squared_error_over_frames(unlimited, mesh, v, 2 + h));
    }
  const size_t most_useful = size_t(std::max_element(gains.begin(), gains.end()) - gains.begin());
  EXPECT_EQ(one.bones[2].name, unlimited.bones[2 + most_useful].name);
  EXPECT_EQ(one.bones[2].rest, unlimited.bones[2 + most_useful].rest);
  // It is the first one the unlimited run chose too, and it helps.
  EXPECT_EQ(most_useful, 0u);
  EXPECT_LT(best.result.mean, rigid_binding_error(min_error).mean);
}

} // namespace
} // namespace gb::test

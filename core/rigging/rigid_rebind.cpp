#include "core/rigging/rigid_rebind.h"

#include "core/error.h"
#include "core/rigging/bone_choice.h"
#include "core/rigging/helper_bones.h"
#include "core/rigging/helper_groups.h"
#include "core/rigging/helper_selection.h"
#include "core/rigging/skin_samples.h"

namespace gb {
namespace {

// Adds the chosen helpers and binds their points to them; returns how many points moved.
int bind_to_helpers(Scene& scene, const SkinSamples& samples, const HelperSelection& selection,
                    std::vector<int>& bones) {
  const std::vector<int> helper_bones = append_helper_bones(scene, samples, selection.groups);
  int moved = 0;
  for (size_t p = 0; p < bones.size(); ++p) {
    if (selection.point_helper[p] < 0) continue;
    bones[p] = helper_bones[size_t(selection.point_helper[p])];
    ++moved;
  }
  return moved;
}

void check_options(const RebindOptions& options) {
  if (!(options.helper_step > 0.0f && options.helper_step <= 1.0f))
    fail_in_file("--helper-step", "must be in (0, 1], not " + std::to_string(options.helper_step));
}

} // namespace

RebindReport rebind_rigidly(Scene& scene, const RebindOptions& options) {
  check_options(options);
  const SkinSamples samples = sample_skin(scene, {});
  const size_t count = samples.points.points.size();
  std::vector<int> bones(count);
  for (size_t i = 0; i < count; ++i) bones[i] = heaviest_bone(samples.points.points[i].weights);
  RebindReport report;
  report.max_weight = rigid_error(samples, bones);
  if (options.method != RebindMethod::MaxWeight) {
    std::vector<BoneChoice> best(count);
    for (size_t i = 0; i < count; ++i) best[i] = min_error_bone(samples, i);
    for (size_t i = 0; i < count; ++i) bones[i] = best[i].bone;
    if (options.method == RebindMethod::Helpers) {
      const std::vector<HelperGroup> groups = helper_groups(samples, options.helper_step);
      const int budget = options.max_bones - int(scene.bones.size());
      const HelperSelection selection = select_helpers(groups, best, budget);
      report.helper_bones = int(selection.groups.size());
      report.helper_vertices = bind_to_helpers(scene, samples, selection, bones);
    }
  }
  bind_points(scene, samples.points, bones);
  report.result = rigid_binding_error(scene);
  return report;
}

RebindMethod parse_rebind_method(const std::string& text) {
  if (text == "max-weight") return RebindMethod::MaxWeight;
  if (text == "min-error") return RebindMethod::MinError;
  if (text == "helpers") return RebindMethod::Helpers;
  fail_in_file("--rebind", "unknown method '" + text + "' (max-weight, min-error or helpers)");
}

} // namespace gb

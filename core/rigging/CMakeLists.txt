# Rigid rebinding (issue #5): one bone per vertex, by heaviest weight, least error or helper
# bones, and the error of a rigid binding against the source skinning.
add_library(goldbridge_core_rigging STATIC
  bone_choice.cpp
  helper_bones.cpp
  helper_groups.cpp
  helper_selection.cpp
  rigid_rebind.cpp
  skin_frames.cpp
  skin_points.cpp
  skin_samples.cpp
  skinning.cpp
)
target_link_libraries(goldbridge_core_rigging PUBLIC goldbridge_core glm::glm)

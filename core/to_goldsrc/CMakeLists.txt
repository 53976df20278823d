# Scene -> game-ready Half-Life model: limits, names, body parts, sequences, and the pipeline
# that runs them with the texture and rigging transforms.
add_library(goldbridge_core_to_goldsrc STATIC
  body_parts.cpp
  bone_limit.cpp
  bone_merge.cpp
  missing_uvs.cpp
  prepare.cpp
  root_motion.cpp
  safe_names.cpp
  sequences_from_animations.cpp
  simplify.cpp
  texture_names.cpp
)
# meshoptimizer (Debian's libmeshoptimizer-dev 0.18): mesh simplification for --max-triangles.
find_package(meshoptimizer REQUIRED)
target_link_libraries(goldbridge_core_to_goldsrc PUBLIC goldbridge_core goldbridge_core_rigging
  goldbridge_core_textures PRIVATE meshoptimizer::meshoptimizer)

add_library(goldbridge_core STATIC
  child_process.cpp
  coordinates.cpp
  error.cpp
  file_source.cpp
  hl_names.cpp
  files.cpp
  outside_files.cpp
  linear_movement.cpp
  math.cpp
  scene.cpp
  submodel_counts.cpp
  strings.cpp
  temp_files.cpp
)
target_link_libraries(goldbridge_core PUBLIC glm::glm)

# Transforms with heavier dependencies live in subfolders, each one library
# (textures: OpenImageIO + libimagequant; rigging: rebinding and bone limits; ...). Listed by
# name: a missing folder is a configure error, not a library silently left out.
add_subdirectory(rigging)
add_subdirectory(textures)
add_subdirectory(to_goldsrc)

add_library(goldbridge_core STATIC
  coordinates.cpp
  error.cpp
  file_source.cpp
  hl_names.cpp
  files.cpp
  linear_movement.cpp
  math.cpp
  scene.cpp
  strings.cpp
)
target_link_libraries(goldbridge_core PUBLIC glm::glm)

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
  strings.cpp
  temp_files.cpp
)
target_link_libraries(goldbridge_core PUBLIC glm::glm)

# Transforms with heavier dependencies live in subfolders, each one library
# (textures: OpenImageIO + libimagequant; rigging: rebinding and bone limits; ...).
file(GLOB core_dirs LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*)
list(SORT core_dirs)
foreach(dir IN LISTS core_dirs)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()

add_library(goldbridge_import_smd STATIC
  smd_nodes.cpp
  smd_reader.cpp
  smd_skeleton.cpp
  smd_time_blocks.cpp
  smd_triangles.cpp
)
target_link_libraries(goldbridge_import_smd PUBLIC goldbridge_core)

# The MDL v10 layout, the compiled-model structs and their decoding (RLE, posing, triangle
# commands), shared by importers/mdl and exporters/mdl.
add_library(goldbridge_mdl_format STATIC
  anim_decode.cpp
  pose.cpp
  triangle_commands.cpp
)
target_include_directories(goldbridge_mdl_format PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(goldbridge_mdl_format PUBLIC goldbridge_core)

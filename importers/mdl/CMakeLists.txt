# GoldSrc .mdl (IDST v10) reader and the MDL -> neutral scene conversion.
add_library(goldbridge_import_mdl STATIC
  mdl_bytes.cpp
  mdl_to_scene.cpp
  mdl_to_scene_game.cpp
  parse_mdl.cpp
  read_geometry.cpp
  read_header.cpp
  read_mdl.cpp
  read_sequences.cpp
  read_skeleton.cpp
  read_textures.cpp
)
target_link_libraries(goldbridge_import_mdl PUBLIC goldbridge_core goldbridge_mdl_format)

# QC scene -> compiled model -> .mdl bytes -> files: geometry, textures, strips, the bone
# table, sequences and their animation, links, serialisation and file writing.
add_library(goldbridge_export_mdl STATIC
  anim_offsets.cpp
  anim_rle.cpp
  bone_table.cpp
  fit_animation.cpp
  geometry.cpp
  links.cpp
  links_hitboxes.cpp
  mdl_compiler.cpp
  motion.cpp
  quantize.cpp
  sequence_groups.cpp
  sequences.cpp
  sequences_bbox.cpp
  sequences_frames.cpp
  serialize.cpp
  serialize_geometry.cpp
  strips.cpp
  textures.cpp
  transitions.cpp
  write_files.cpp
)
target_include_directories(goldbridge_export_mdl PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(goldbridge_export_mdl PUBLIC goldbridge_core goldbridge_mdl_format)

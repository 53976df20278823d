# QC scene -> compiled model -> .mdl bytes -> files.
# Geometry, textures, strips, serialisation and file writing live here; the bone table,
# sequences and links come from their own files, listed only once they exist so that the
# library always builds (re-run cmake when they appear).
add_library(goldbridge_export_mdl STATIC
  anim_offsets.cpp
  fit_animation.cpp
  geometry.cpp
  mdl_compiler.cpp
  serialize.cpp
  serialize_geometry.cpp
  strips.cpp
  textures.cpp
  write_files.cpp
)

set(gb_compile_step_stems bone_table sequences motion quantize anim_rle transitions
    sequence_groups links)
foreach(stem IN LISTS gb_compile_step_stems)
  file(GLOB stem_files CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}
    ${CMAKE_CURRENT_SOURCE_DIR}/${stem}.cpp ${CMAKE_CURRENT_SOURCE_DIR}/${stem}_*.cpp)
  list(SORT stem_files)
  foreach(f IN LISTS stem_files)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${f})
      target_sources(goldbridge_export_mdl PRIVATE ${f})
    endif()
  endforeach()
endforeach()

target_include_directories(goldbridge_export_mdl PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(goldbridge_export_mdl PUBLIC goldbridge_core goldbridge_mdl_format)

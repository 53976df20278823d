# The sequence, bone-table and link steps of the MDL compiler. Until exporters/mdl builds a
# library containing them, the step sources are compiled straight into the test.
set(anim_step_sources
  ${PROJECT_SOURCE_DIR}/exporters/mdl/anim_rle.cpp
  ${PROJECT_SOURCE_DIR}/exporters/mdl/bone_table.cpp
  ${PROJECT_SOURCE_DIR}/exporters/mdl/links.cpp
  ${PROJECT_SOURCE_DIR}/exporters/mdl/links_hitboxes.cpp
  ${PROJECT_SOURCE_DIR}/exporters/mdl/motion.cpp
  ${PROJECT_SOURCE_DIR}/exporters/mdl/quantize.cpp
  ${PROJECT_SOURCE_DIR}/exporters/mdl/sequence_groups.cpp
  ${PROJECT_SOURCE_DIR}/exporters/mdl/sequences.cpp
  ${PROJECT_SOURCE_DIR}/exporters/mdl/sequences_bbox.cpp
  ${PROJECT_SOURCE_DIR}/exporters/mdl/sequences_frames.cpp
  ${PROJECT_SOURCE_DIR}/exporters/mdl/transitions.cpp)

set(anim_tests
  anim_rle_test.cpp
  bone_table_test.cpp
  corpus_rle_test.cpp
  hitboxes_test.cpp
  motion_test.cpp
  quantize_test.cpp
  sequences_test.cpp)

set(anim_uses_library OFF)
if(TARGET goldbridge_export_mdl)
  get_target_property(export_mdl_sources goldbridge_export_mdl SOURCES)
  if(export_mdl_sources MATCHES "sequences_frames.cpp")
    set(anim_uses_library ON)
  endif()
endif()

if(anim_uses_library)
  set(anim_libs goldbridge_export_mdl)
  # Against Valve's output: needs the QC reader (sources) and the MDL reader (reference).
  if(TARGET goldbridge_import_qc AND TARGET goldbridge_import_mdl)
    list(APPEND anim_tests reference_compare_test.cpp valve_compare_test.cpp)
    list(APPEND anim_libs goldbridge_import_qc goldbridge_import_mdl)
  endif()
  gb_add_test(NAME test_compile_anim SOURCES ${anim_tests} LIBS ${anim_libs})
else()
  gb_add_test(NAME test_compile_anim SOURCES ${anim_tests} ${anim_step_sources}
    LIBS goldbridge_core goldbridge_mdl_format)
endif()

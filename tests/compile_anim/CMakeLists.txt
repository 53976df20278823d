# The sequence, bone-table and link steps of the MDL compiler, and whole compiles against the
# models Valve's studiomdl and studiomdl++ made from the same sources.
gb_add_test(NAME test_compile_anim
  SOURCES
    anim_rle_test.cpp
    bone_table_test.cpp
    corpus_rle_test.cpp
    hitboxes_test.cpp
    motion_test.cpp
    quantize_test.cpp
    sequences_test.cpp
    reference_compare_test.cpp
    valve_compare_test.cpp
  LIBS goldbridge_export_mdl goldbridge_import_qc goldbridge_import_mdl)

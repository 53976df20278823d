# The MDL compiler: geometry, strips and serialisation on hand-built scenes; compile_model and
# the corpus once the steps and the QC / MDL readers they need are in the tree.
set(compile_test_sources geometry_test.cpp strips_test.cpp serialize_test.cpp)
set(compile_test_libs goldbridge_export_mdl)

set(steps_dir ${PROJECT_SOURCE_DIR}/exporters/mdl)
if(EXISTS ${steps_dir}/bone_table.cpp AND EXISTS ${steps_dir}/sequences.cpp
    AND EXISTS ${steps_dir}/links.cpp)
  list(APPEND compile_test_sources compile_model_test.cpp)
  if(TARGET goldbridge_import_qc AND TARGET goldbridge_import_mdl)
    list(APPEND compile_test_sources corpus_compile_test.cpp)
    list(APPEND compile_test_libs goldbridge_import_qc goldbridge_import_mdl
      goldbridge_test_assimp_check)
  endif()
endif()

gb_add_test(NAME test_compile SOURCES ${compile_test_sources} LIBS ${compile_test_libs})

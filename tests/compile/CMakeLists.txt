# The MDL compiler: geometry, strips and serialisation on hand-built scenes, compile_model, and
# the corpus compiles (QC reader in, MDL reader and Assimp's HL1 importer to check).
gb_add_test(NAME test_compile
  SOURCES geometry_test.cpp strips_test.cpp serialize_test.cpp compile_model_test.cpp
    corpus_compile_test.cpp targets_compile_test.cpp
  LIBS goldbridge_export_mdl goldbridge_import_qc goldbridge_import_mdl goldbridge_core_to_goldsrc
    goldbridge_test_assimp_check)

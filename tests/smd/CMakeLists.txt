gb_add_test(NAME test_smd
  SOURCES
    smd_corpus_test.cpp
    smd_features_test.cpp
    smd_malformed_test.cpp
    smd_mutation_test.cpp
    smd_non_finite_test.cpp
    smd_number_test.cpp
    smd_writer_test.cpp
  LIBS goldbridge_import_smd goldbridge_export_smd)

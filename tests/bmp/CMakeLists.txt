gb_add_test(NAME test_bmp
  SOURCES bmp_corpus_test.cpp bmp_limits_test.cpp bmp_synthetic_test.cpp
  LIBS goldbridge_import_bmp goldbridge_export_bmp)

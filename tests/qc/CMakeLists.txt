gb_add_test(NAME test_qc
  SOURCES qc_tokenizer_test.cpp qc_reader_test.cpp qc_corpus_test.cpp qc_roundtrip_test.cpp
    qc_fragment_test.cpp
  LIBS goldbridge_import_qc goldbridge_export_qc)

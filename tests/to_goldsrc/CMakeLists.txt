gb_add_test(NAME test_to_goldsrc
  SOURCES body_parts_test.cpp bone_limit_test.cpp names_and_sequences_test.cpp targets_test.cpp simplify_test.cpp
  LIBS goldbridge_core_to_goldsrc)

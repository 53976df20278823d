gb_add_test(NAME test_decompile
  SOURCES decompile_roundtrip_test.cpp gltf_round_trip_test.cpp model_equivalence.cpp
    ${PROJECT_SOURCE_DIR}/tests/pose/model_vs_model.cpp
  LIBS goldbridge_cli_commands goldbridge_import_mdl goldbridge_mdl_format)

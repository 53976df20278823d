# Malformed-input suite (issue #7): damaged files generated at run time from fixtures/crate and
# the corpus, each run through the goldbridge command, which must fail cleanly.
find_package(nlohmann_json REQUIRED)
gb_add_test(NAME test_malformed
  SOURCES
    malformed_support.cpp
    mdl_damage.cpp
    bmp_malformed_test.cpp
    fbx_malformed_test.cpp
    files_malformed_test.cpp
    gltf_malformed_test.cpp
    interrupted_test.cpp
    mdl_corpus_malformed_test.cpp
    mdl_malformed_test.cpp
    outside_files_test.cpp
    output_over_input_test.cpp
    parse_gltf_test.cpp
    qc_malformed_test.cpp
    smd_malformed_test.cpp
  LIBS goldbridge_import_gltf goldbridge_mdl_format nlohmann_json::nlohmann_json)
add_dependencies(test_malformed goldbridge)

# Issue #12, hostile and odd inputs round two: nesting, text encodings and names, budgets.
find_package(ZLIB REQUIRED)
gb_add_test(NAME test_malformed_text
  SOURCES
    malformed_support.cpp
    mdl_damage.cpp
    budget_malformed_test.cpp
    depth_malformed_test.cpp
    names_malformed_test.cpp
    text_malformed_test.cpp
  LIBS goldbridge_mdl_format nlohmann_json::nlohmann_json ZLIB::ZLIB)
add_dependencies(test_malformed_text goldbridge)

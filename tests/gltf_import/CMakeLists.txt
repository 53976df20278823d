find_package(TinyGLTF REQUIRED)

set(gltf_import_libs goldbridge_import_gltf goldbridge_export_gltf TinyGLTF::TinyGLTF)
set(gltf_import_sources
  gltf_import_corpus_test.cpp
  gltf_import_damaged_test.cpp
  gltf_import_features_test.cpp
  gltf_import_malformed_test.cpp
  gltf_import_skinning_test.cpp
  gltf_import_support.cpp
  gltf_import_round_trip_test.cpp # starts from corpus MDLs
)
list(APPEND gltf_import_libs goldbridge_import_mdl)
gb_add_test(NAME test_gltf_import SOURCES ${gltf_import_sources} LIBS ${gltf_import_libs})

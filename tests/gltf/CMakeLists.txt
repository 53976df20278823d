find_package(TinyGLTF REQUIRED)

set(gltf_test_libs goldbridge_export_gltf TinyGLTF::TinyGLTF)
set(gltf_test_sources gltf_read.cpp gltf_test_scene.cpp gltf_validator.cpp gltf_writer_test.cpp)
# The corpus part needs the MDL reader and its scene conversion.
if(TARGET goldbridge_import_mdl AND EXISTS ${PROJECT_SOURCE_DIR}/importers/mdl/mdl_to_scene.h)
  list(APPEND gltf_test_sources gltf_corpus_test.cpp gltf_walk_test.cpp)
  list(APPEND gltf_test_libs goldbridge_import_mdl)
  gb_add_test(NAME test_gltf_bindpose SOURCES gltf_corpus_bindpose_test.cpp gltf_read.cpp LIBS goldbridge_export_gltf TinyGLTF::TinyGLTF goldbridge_import_mdl goldbridge_import_qc goldbridge_export_mdl)
endif()
gb_add_test(NAME test_gltf SOURCES ${gltf_test_sources} LIBS ${gltf_test_libs})

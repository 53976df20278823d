find_package(TinyGLTF REQUIRED)

gb_add_test(NAME test_gltf
  SOURCES gltf_read.cpp gltf_test_scene.cpp gltf_validator.cpp gltf_writer_test.cpp
    gltf_corpus_test.cpp gltf_walk_test.cpp
  LIBS goldbridge_export_gltf TinyGLTF::TinyGLTF goldbridge_import_mdl)
gb_add_test(NAME test_gltf_bindpose SOURCES gltf_corpus_bindpose_test.cpp gltf_read.cpp
  LIBS goldbridge_export_gltf TinyGLTF::TinyGLTF goldbridge_import_mdl goldbridge_import_qc
    goldbridge_export_mdl)

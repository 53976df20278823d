# Assimp importer (OBJ/FBX/DAE) and OpenImageIO image reader.
# libassimp without its CMake target's direct libdraco (importers/assimp/CMakeLists.txt says why).
find_library(GOLDBRIDGE_ASSIMP_LIBRARY NAMES assimp REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OpenImageIO REQUIRED IMPORTED_TARGET OpenImageIO)

set(assimp_import_libs goldbridge_import_assimp goldbridge_import_image goldbridge_core
  ${GOLDBRIDGE_ASSIMP_LIBRARY} PkgConfig::OpenImageIO)
set(assimp_import_sources
  assimp_import_corpus_test.cpp
  assimp_import_formats_test.cpp
  assimp_import_frame_test.cpp
  assimp_import_memory_test.cpp
  assimp_import_skinning_test.cpp
  assimp_import_support.cpp
  image_reader_test.cpp
  picture_header_test.cpp
  assimp_import_versus_gltf_test.cpp # the same Blender character through glTF and FBX
  assimp_import_versus_mdl_test.cpp # Assimp's raw texels against our MDL reader's textures
)
list(APPEND assimp_import_libs goldbridge_import_gltf goldbridge_import_mdl)
gb_add_test(NAME test_assimp_import SOURCES ${assimp_import_sources} LIBS ${assimp_import_libs})

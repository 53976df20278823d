find_package(GTest REQUIRED)
include(GoogleTest)

# Shared helpers for tests: corpus location, temporary folders.
add_library(goldbridge_test_support STATIC support/test_support.cpp)
target_link_libraries(goldbridge_test_support PUBLIC goldbridge_core GTest::gtest)
target_compile_definitions(goldbridge_test_support PUBLIC
  GOLDBRIDGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  GOLDBRIDGE_BINARY_DIR="${PROJECT_BINARY_DIR}")

# Assimp's HL1 importer as a second reader of compiled models. Plain libassimp, as in
# importers/assimp/CMakeLists.txt: the assimp::assimp target would load libdraco (and its
# copy of tinygltf) ahead of Debian's libtinygltf in tests that also read glTF.
find_library(GOLDBRIDGE_ASSIMP_LIBRARY NAMES assimp REQUIRED)
add_library(goldbridge_test_assimp_check STATIC support/mdl_assimp_check.cpp)
target_link_libraries(goldbridge_test_assimp_check PUBLIC goldbridge_mdl_format GTest::gtest
  ${GOLDBRIDGE_ASSIMP_LIBRARY})

# gb_add_test(NAME name SOURCES ... LIBS ...): one GoogleTest executable registered with CTest.
function(gb_add_test)
  cmake_parse_arguments(T "" "NAME" "SOURCES;LIBS" ${ARGN})
  add_executable(${T_NAME} ${T_SOURCES})
  target_link_libraries(${T_NAME} PRIVATE goldbridge_test_support ${T_LIBS} GTest::gtest_main)
  gtest_discover_tests(${T_NAME} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60
    PROPERTIES ENVIRONMENT "GOLDBRIDGE_CLI=$<TARGET_FILE:goldbridge>")
endfunction()

# One folder per area, each with its own CMakeLists.txt calling gb_add_test. Listed by name: a
# missing folder is a configure error, not a suite silently left out.
foreach(dir IN ITEMS assimp_guard assimp_import batch blender_import bmp cli compile compile_anim
    convert_to_hl core decompile gltf gltf_import install malformed mdl pose qc rigging smd textures
    to_goldsrc)
  add_subdirectory(${dir})
endforeach()

find_package(GTest REQUIRED)
include(GoogleTest)

# Test code is assertions around library calls, so it is compiled for build time (issue #16):
# -O1 -g1 (line tables, for a failure's backtrace) takes half the CPU of -O2 -g
# (tests/cli/cli_test.cpp: 11.3 s -> 6.4 s); the libraries under test keep the build type's
# flags. GoogleTest and the standard headers every test reads are parsed once, into one
# precompiled header all test targets reuse (another 1.1 s off each test file).
set(GOLDBRIDGE_TEST_FLAGS -O1 -g1 CACHE STRING
  "Compile options of the test code (the libraries under test keep the build type's)")
option(GOLDBRIDGE_TEST_PCH "One precompiled header (GoogleTest, std) for every test target" ON)

# Shared helpers for tests: corpus location, temporary folders. It makes the tests' PCH.
add_library(goldbridge_test_support STATIC
  support/test_support.cpp
)
target_link_libraries(goldbridge_test_support PUBLIC goldbridge_core GTest::gtest)
target_compile_definitions(goldbridge_test_support PUBLIC
  GOLDBRIDGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  GOLDBRIDGE_BINARY_DIR="${PROJECT_BINARY_DIR}")
target_compile_options(goldbridge_test_support PRIVATE ${GOLDBRIDGE_TEST_FLAGS}
  "$<$<CXX_COMPILER_ID:GNU>:-Wno-array-bounds;-Wno-stringop-overflow>")
if(GOLDBRIDGE_TEST_PCH)
  target_precompile_headers(goldbridge_test_support PRIVATE
    <gtest/gtest.h>
    <filesystem>
    <string>
    <vector>
  )
endif()

# gb_test_code(target): the test flags and the shared PCH. Same flags as the PCH's maker, or
# the compiler refuses (clang) or ignores (gcc) it. ccache caches PCH users only when told
# to ignore the PCH's defines and time macros, so its launcher gets that sloppiness here.
function(gb_test_code target)
  target_compile_options(${target} PRIVATE ${GOLDBRIDGE_TEST_FLAGS})
  # GCC 12 at -O1 sees a memcpy past a std::string in `std::string&& + const char*` (false
  # -Warray-bounds and -Wstringop-overflow, GCC bug 105651), e.g. in
  # tests/malformed/depth_malformed_test.cpp and tests/to_goldsrc/names_and_sequences_test.cpp.
  target_compile_options(${target} PRIVATE
    "$<$<CXX_COMPILER_ID:GNU>:-Wno-array-bounds;-Wno-stringop-overflow>")
  if(NOT GOLDBRIDGE_TEST_PCH)
    return()
  endif()
  target_precompile_headers(${target} REUSE_FROM goldbridge_test_support)
  if(CMAKE_CXX_COMPILER_LAUNCHER MATCHES "ccache")
    set_target_properties(${target} PROPERTIES CXX_COMPILER_LAUNCHER
      "env;CCACHE_SLOPPINESS=pch_defines,time_macros;${CMAKE_CXX_COMPILER_LAUNCHER}")
  endif()
endfunction()

# Assimp's HL1 importer as a second reader of compiled models. Plain libassimp, as in
# importers/assimp/CMakeLists.txt: the assimp::assimp target would load libdraco (and its
# copy of tinygltf) ahead of Debian's libtinygltf in tests that also read glTF.
find_library(GOLDBRIDGE_ASSIMP_LIBRARY NAMES assimp REQUIRED)
add_library(goldbridge_test_assimp_check STATIC
  support/mdl_assimp_check.cpp
)
target_link_libraries(goldbridge_test_assimp_check PUBLIC goldbridge_mdl_format GTest::gtest
  goldbridge_test_support ${GOLDBRIDGE_ASSIMP_LIBRARY})
gb_test_code(goldbridge_test_assimp_check)

# gb_add_test(NAME name SOURCES ... LIBS ...): one GoogleTest executable registered with CTest.
function(gb_add_test)
  cmake_parse_arguments(T "" "NAME" "SOURCES;LIBS" ${ARGN})
  add_executable(${T_NAME} ${T_SOURCES})
  target_link_libraries(${T_NAME} PRIVATE goldbridge_test_support ${T_LIBS} GTest::gtest_main)
  gb_test_code(${T_NAME})
  gtest_discover_tests(${T_NAME} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60
    PROPERTIES ENVIRONMENT "GOLDBRIDGE_CLI=$<TARGET_FILE:goldbridge>")
endfunction()

# One folder per area, each with its own CMakeLists.txt calling gb_add_test. Listed by name: a
# missing folder is a configure error, not a suite silently left out.
foreach(dir IN ITEMS assimp_guard assimp_import batch blender_import bmp cli compile compile_anim
    convert_to_hl core decompile gltf gltf_import install malformed mdl pose qc render rigging smd
    targets textures to_goldsrc)
  add_subdirectory(${dir})
endforeach()

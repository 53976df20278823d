cmake_minimum_required(VERSION 3.25)
project(goldbridge VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

option(GOLDBRIDGE_WERROR "Treat warnings as errors" OFF)
option(GOLDBRIDGE_TESTS "Build the GoogleTest suite" ON)
option(GOLDBRIDGE_BENCH "Build the benchmarks in bench/" ON)
option(GOLDBRIDGE_FUZZ "Build the libFuzzer targets in fuzz/ (clang; adds ASan + UBSan)" OFF)

add_compile_options(-Wall -Wextra -Wpedantic)
if(GOLDBRIDGE_FUZZ)
  add_compile_options(-fsanitize=address,undefined,fuzzer-no-link -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(GOLDBRIDGE_WERROR)
  add_compile_options(-Werror)
endif()

find_package(glm REQUIRED)

# The build tree has the installed tree's layout: programs in bin/, the OpenImageIO module in
# lib/goldbridge/. A program finds the module from its own place (importers/image), so the
# build, `cmake --install` to any prefix, a moved tree and the Debian package work alike.
set(GOLDBRIDGE_BIN_DIR bin)
set(GOLDBRIDGE_MODULE_DIR lib/goldbridge)
set(GOLDBRIDGE_DOC_DIR share/doc/goldbridge)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/${GOLDBRIDGE_BIN_DIR})

# Every library sees the project root, so includes read "core/scene.h", "importers/smd/...".
include_directories(${PROJECT_SOURCE_DIR})

add_subdirectory(core)
add_subdirectory(formats)
add_subdirectory(importers)
add_subdirectory(exporters)

# Everything the command line and the benchmarks link.
add_library(goldbridge_all INTERFACE)
target_link_libraries(goldbridge_all INTERFACE goldbridge_core goldbridge_mdl_format
  goldbridge_core_textures goldbridge_core_rigging goldbridge_core_to_goldsrc
  goldbridge_import_image goldbridge_import_assimp goldbridge_import_bmp goldbridge_import_smd
  goldbridge_import_qc goldbridge_import_mdl goldbridge_import_gltf
  goldbridge_export_bmp goldbridge_export_smd goldbridge_export_qc goldbridge_export_mdl
  goldbridge_export_gltf goldbridge_export_render)

add_subdirectory(cli)

# cmake --install build --prefix P: P/bin/goldbridge, P/lib/goldbridge/ (the image module, in
# importers/image), P/share/doc/goldbridge (README, licence), P/share/man/man1 (in cli/).
install(FILES README.md LICENSE DESTINATION ${GOLDBRIDGE_DOC_DIR})

if(GOLDBRIDGE_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(GOLDBRIDGE_BENCH)
  add_subdirectory(bench)
endif()
if(GOLDBRIDGE_FUZZ)
  add_subdirectory(fuzz)
endif()

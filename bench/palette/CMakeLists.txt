# Palette quality and speed against pngquant (issue #5); driven by run.sh, never by CTest.
find_package(PkgConfig REQUIRED)
pkg_check_modules(GB_BENCH_OIIO REQUIRED IMPORTED_TARGET OpenImageIO Imath)
# test_images.cpp: the tests' OpenImageIO decoder, so that both read images the same way.
add_executable(palette_bench palette_bench.cpp ${PROJECT_SOURCE_DIR}/tests/textures/test_images.cpp)
target_link_libraries(palette_bench PRIVATE goldbridge_core_textures goldbridge_image_compare
  goldbridge_import_gltf goldbridge_import_bmp PkgConfig::GB_BENCH_OIIO)

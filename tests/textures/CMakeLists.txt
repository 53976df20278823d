find_package(PkgConfig REQUIRED)
pkg_check_modules(GB_TEST_OIIO REQUIRED IMPORTED_TARGET OpenImageIO Imath)
gb_add_test(NAME test_textures
  SOURCES resample_test.cpp resize_test.cpp srgb_test.cpp palette_test.cpp scene_textures_test.cpp test_images.cpp
  # GB_GOMP_LIBRARY (core/textures): the test sets the caller's OpenMP team size.
  LIBS goldbridge_core_textures goldbridge_image_compare PkgConfig::GB_TEST_OIIO ${GB_GOMP_LIBRARY})

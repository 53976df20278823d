# Texture transforms of the glTF/OBJ/FBX -> Half-Life path: power-of-two resizing in linear
# light (OpenImageIO), 8-bit palettes (libimagequant), base-colour textures.
find_package(PkgConfig REQUIRED)
# pkg-config rather than OpenImageIOConfig.cmake: Debian's config names /usr/include/opencv4
# as an include folder, which CMake refuses when libopencv-dev is absent.
pkg_check_modules(GB_OIIO REQUIRED IMPORTED_TARGET OpenImageIO Imath)
pkg_check_modules(GB_IMAGEQUANT REQUIRED IMPORTED_TARGET imagequant)
# libimagequant runs OpenMP teams; palette_liq.cpp pins them to one thread (see there), which
# needs the OpenMP runtime the library was linked with (GNU libgomp, also under clang).
find_library(GB_GOMP_LIBRARY NAMES gomp libgomp.so.1 REQUIRED)

add_library(goldbridge_core_textures STATIC
  base_color.cpp
  image_compare.cpp
  palette.cpp
  palette_exact.cpp
  palette_liq.cpp
  resample.cpp
  resize.cpp
  scene_textures.cpp
  srgb.cpp
  texture_checks.cpp
)
target_link_libraries(goldbridge_core_textures PUBLIC goldbridge_core
  PRIVATE PkgConfig::GB_OIIO PkgConfig::GB_IMAGEQUANT ${GB_GOMP_LIBRARY})

# Texture transforms of the glTF/OBJ/FBX -> Half-Life path: power-of-two resizing in linear
# light (OpenImageIO's filters, written out in resample.cpp so that the command does not load
# libOpenImageIO_Util at start-up), 8-bit palettes (libimagequant), base-colour textures.
find_package(PkgConfig REQUIRED)
pkg_check_modules(GB_IMAGEQUANT REQUIRED IMPORTED_TARGET imagequant)
# libimagequant runs OpenMP teams; palette_liq.cpp pins them to one thread (see there), which
# needs the OpenMP runtime the library was linked with (GNU libgomp, also under clang).
find_library(GB_GOMP_LIBRARY NAMES gomp libgomp.so.1 REQUIRED)

add_library(goldbridge_core_textures STATIC
  base_color.cpp
  palette.cpp
  palette_exact.cpp
  palette_liq.cpp
  resample.cpp
  resize.cpp
  scene_textures.cpp
  srgb.cpp
  texture_checks.cpp
  vertex_colors.cpp
)
target_link_libraries(goldbridge_core_textures PUBLIC goldbridge_core
  PRIVATE PkgConfig::GB_IMAGEQUANT ${GB_GOMP_LIBRARY})

# Measuring what a texture transform lost (PSNR), for the tests and bench/palette only: a
# library of its own, so that nothing the command ships carries it.
add_library(goldbridge_image_compare STATIC
  image_compare.cpp
)
target_link_libraries(goldbridge_image_compare PUBLIC goldbridge_core)

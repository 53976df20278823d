# Image files (PNG, JPEG, TGA, BMP, WebP, ...) through OpenImageIO into RGBA8 scene images.
# OpenImageIO lives in a module loaded on first use (oiio_decoder.h says why); programs that
# link goldbridge_import_image do not load it at start. pkg-config rather than find_package:
# Debian 12's OpenImageIOConfig.cmake names /usr/include/opencv4, which exists only when
# OpenCV's headers are installed.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OpenImageIO REQUIRED IMPORTED_TARGET OpenImageIO)

add_library(goldbridge_image_oiio MODULE oiio_decoder.cpp)
target_link_libraries(goldbridge_image_oiio PRIVATE PkgConfig::OpenImageIO)

add_library(goldbridge_import_image STATIC image_reader.cpp picture_header.cpp)
target_link_libraries(goldbridge_import_image PUBLIC goldbridge_core PRIVATE ${CMAKE_DL_LIBS})
target_compile_definitions(goldbridge_import_image
  PRIVATE GOLDBRIDGE_IMAGE_OIIO_MODULE="$<TARGET_FILE:goldbridge_image_oiio>")
add_dependencies(goldbridge_import_image goldbridge_image_oiio)

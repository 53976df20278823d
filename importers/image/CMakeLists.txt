# Image files (PNG, JPEG, TGA, BMP, WebP, ...) through OpenImageIO into RGBA8 scene images.
# Through pkg-config: Debian 12's OpenImageIOConfig.cmake names /usr/include/opencv4, which
# exists only when OpenCV's headers are installed.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OpenImageIO REQUIRED IMPORTED_TARGET OpenImageIO)

add_library(goldbridge_import_image STATIC image_reader.cpp)
target_link_libraries(goldbridge_import_image PUBLIC goldbridge_core PRIVATE PkgConfig::OpenImageIO)

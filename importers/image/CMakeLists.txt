# Image files (PNG, JPEG, TGA, BMP, WebP, ...) through OpenImageIO into RGBA8 scene images.
# OpenImageIO lives in a module loaded on first use (oiio_decoder.h says why); programs that
# link goldbridge_import_image do not load it at start. pkg-config rather than find_package:
# Debian 12's OpenImageIOConfig.cmake names /usr/include/opencv4, which exists only when
# OpenCV's headers are installed.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OpenImageIO REQUIRED IMPORTED_TARGET OpenImageIO)

add_library(goldbridge_image_oiio MODULE
  oiio_decoder.cpp
)
target_link_libraries(goldbridge_image_oiio PRIVATE PkgConfig::OpenImageIO)
# Found from the running program's folder (image_reader.cpp): bin/../lib/goldbridge/.
set_target_properties(goldbridge_image_oiio PROPERTIES
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/${GOLDBRIDGE_MODULE_DIR})
install(TARGETS goldbridge_image_oiio LIBRARY DESTINATION ${GOLDBRIDGE_MODULE_DIR})

add_library(goldbridge_import_image STATIC
  image_reader.cpp
  picture_header.cpp
)
target_link_libraries(goldbridge_import_image PUBLIC goldbridge_core PRIVATE ${CMAKE_DL_LIBS})
target_compile_definitions(goldbridge_import_image
  PRIVATE GOLDBRIDGE_IMAGE_MODULE_RELATIVE="${GOLDBRIDGE_MODULE_DIR}/$<TARGET_FILE_NAME:goldbridge_image_oiio>")
add_dependencies(goldbridge_import_image goldbridge_image_oiio)

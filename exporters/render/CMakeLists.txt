#Software renderer of compiled models(posing, camera framing, rasterizing, shading) and its
#PNG output through the glTF exporter's encoder.
add_library(goldbridge_export_render STATIC
                camera.cpp font.cpp png.cpp posing.cpp raster.cpp render.cpp shading.cpp sheet.cpp)
    target_link_libraries(goldbridge_export_render PUBLIC goldbridge_core goldbridge_mdl_format
                              PRIVATE goldbridge_export_gltf)

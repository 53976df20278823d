# The MDL v10 layout, the compiled-model structs and their decoding (RLE, posing), shared by
# importers/mdl and exporters/mdl.
add_library(goldbridge_mdl_format INTERFACE)
target_include_directories(goldbridge_mdl_format INTERFACE ${PROJECT_SOURCE_DIR})

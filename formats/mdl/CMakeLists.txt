# Header-only: the MDL v10 layout shared by importers/mdl and exporters/mdl.
add_library(goldbridge_mdl_layout INTERFACE)
target_include_directories(goldbridge_mdl_layout INTERFACE ${PROJECT_SOURCE_DIR})

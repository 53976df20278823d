add_library(goldbridge_export_smd STATIC
  smd_writer.cpp
)
target_link_libraries(goldbridge_export_smd PUBLIC goldbridge_core)

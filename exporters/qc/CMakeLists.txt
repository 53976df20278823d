add_library(goldbridge_export_qc STATIC
  qc_compilable_names.cpp
  qc_file_plan.cpp
  qc_text_bodies.cpp
  qc_text_header.cpp
  qc_text_sequences.cpp
  qc_writer.cpp
)
target_link_libraries(goldbridge_export_qc PUBLIC goldbridge_core goldbridge_export_smd
  goldbridge_export_bmp PRIVATE goldbridge_core_to_goldsrc goldbridge_mdl_format)

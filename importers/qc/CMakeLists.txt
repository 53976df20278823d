add_library(goldbridge_import_qc STATIC
  qc_bodies.cpp
  qc_fragment.cpp
  qc_lexer.cpp
  qc_reader.cpp
  qc_sequence.cpp
  qc_simple_commands.cpp
  qc_smd_loading.cpp
  qc_textures.cpp
  qc_tokenizer.cpp
)
target_link_libraries(goldbridge_import_qc PUBLIC goldbridge_core goldbridge_import_smd
  goldbridge_import_bmp)

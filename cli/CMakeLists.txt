find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
find_package(TinyGLTF REQUIRED) # its version, for --version
find_package(PNG REQUIRED)
find_package(ZLIB REQUIRED)

add_library(goldbridge_cli_commands STATIC
  batch_command.cpp
  batch_index.cpp
  batch_inputs.cpp
  batch_plan.cpp
  batch_preview.cpp
  batch_progress.cpp
  batch_report.cpp
  batch_run.cpp
  batch_walk.cpp
  compile_command.cpp
  convert_command.cpp
  info.cpp
  info_preflight.cpp
  input_kinds.cpp
  load_scene.cpp
  render_command.cpp
)
target_link_libraries(goldbridge_cli_commands PUBLIC goldbridge_all nlohmann_json::nlohmann_json
  Threads::Threads)

add_executable(goldbridge
  main.cpp
  version.cpp
)
target_link_libraries(goldbridge PRIVATE goldbridge_cli_commands CLI11::CLI11 PNG::PNG ZLIB::ZLIB
  ${GOLDBRIDGE_ASSIMP_LIBRARY})
target_compile_definitions(goldbridge PRIVATE GOLDBRIDGE_VERSION="${PROJECT_VERSION}"
  GOLDBRIDGE_TINYGLTF_VERSION="${TinyGLTF_VERSION}")
# Option parsing is CLI11 templates, whose -O2 -g code costs main.cpp 22 s of CPU, the most of
# any file; at -O1 -g1 it is 12.6 s, and how fast the arguments are parsed does not matter.
set_source_files_properties(main.cpp PROPERTIES COMPILE_OPTIONS "-O1;-g1")
install(TARGETS goldbridge RUNTIME DESTINATION ${GOLDBRIDGE_BIN_DIR})

# share/man/man1/goldbridge.1: the command's --help texts as a man page (scripts/make-man.sh).
set(goldbridge_man ${PROJECT_BINARY_DIR}/share/man/man1/goldbridge.1)
add_custom_command(OUTPUT ${goldbridge_man}
  COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/make-man.sh $<TARGET_FILE:goldbridge> ${goldbridge_man}
  DEPENDS goldbridge ${PROJECT_SOURCE_DIR}/scripts/make-man.sh
  COMMENT "Writing the goldbridge(1) man page")
add_custom_target(goldbridge_man ALL DEPENDS ${goldbridge_man})
install(FILES ${goldbridge_man} DESTINATION share/man/man1)

find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)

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

add_executable(goldbridge main.cpp)
target_link_libraries(goldbridge PRIVATE goldbridge_cli_commands CLI11::CLI11)

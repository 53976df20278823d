find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)

add_library(goldbridge_cli_commands STATIC
  compile_command.cpp
  convert_command.cpp
  info.cpp
  load_scene.cpp
)
target_link_libraries(goldbridge_cli_commands PUBLIC goldbridge_all nlohmann_json::nlohmann_json)

add_executable(goldbridge main.cpp)
target_link_libraries(goldbridge PRIVATE goldbridge_cli_commands CLI11::CLI11)

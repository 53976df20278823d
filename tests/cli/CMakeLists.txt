find_package(nlohmann_json REQUIRED)
gb_add_test(NAME test_cli SOURCES cli_test.cpp LIBS nlohmann_json::nlohmann_json)
add_dependencies(test_cli goldbridge)

# Target profiles and fitting a model to an engine (issue #15): --target goldsrc|xash,
# info --target, --max-texture refused up front, --max-triangles simplification, end to end.
find_package(nlohmann_json REQUIRED)
gb_add_test(NAME test_targets
  SOURCES capsule_smd.cpp simplify_test.cpp targets_cli_test.cpp
  LIBS goldbridge_cli_commands)
add_dependencies(test_targets goldbridge)

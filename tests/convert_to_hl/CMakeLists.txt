# glTF / FBX / OBJ -> Half-Life model, end to end: the Blender fixtures and the corpus samples
# converted, compiled, read back by the project's reader and by Assimp, and posed against the
# source's own skinning.
gb_add_test(NAME test_convert_to_hl
  SOURCES convert_support.cpp convert_fixtures_test.cpp convert_corpus_test.cpp
    convert_cli_test.cpp root_motion_test.cpp smd_and_long_clip_test.cpp
    ${PROJECT_SOURCE_DIR}/tests/pose/model_vs_model.cpp
    ${PROJECT_SOURCE_DIR}/tests/pose/source_pose.cpp
  LIBS goldbridge_cli_commands goldbridge_test_assimp_check)
add_dependencies(test_convert_to_hl goldbridge)

# Blender (Debian's, headless) imports the glTF export of every corpus model: one Blender
# process for all files, so the test has its own CTest time limit.
find_package(TinyGLTF REQUIRED)
add_executable(test_blender_import blender_import_test.cpp
  ${PROJECT_SOURCE_DIR}/tests/gltf/gltf_read.cpp)
target_link_libraries(test_blender_import PRIVATE goldbridge_test_support goldbridge_export_gltf
  goldbridge_export_mdl goldbridge_import_mdl goldbridge_import_qc TinyGLTF::TinyGLTF
  GTest::gtest_main)
gb_test_code(test_blender_import)
gtest_discover_tests(test_blender_import WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
  DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)

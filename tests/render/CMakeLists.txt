# `goldbridge render` and `--sheet`: bytes, options, pictures of every corpus model; the
# renderer's shading rules on models built in memory; batch --previews in headless Chromium.
gb_add_test(NAME test_render SOURCES render_test.cpp render_sheet_test.cpp batch_previews_test.cpp
  render_library_test.cpp render_fixture.cpp
  LIBS goldbridge_export_render goldbridge_export_bmp goldbridge_import_image)
add_dependencies(test_render goldbridge)

# Held against Blender (one Blender process for every case), so it has its own time limit.
add_executable(test_render_blender blender_compare_test.cpp render_fixture.cpp)
target_link_libraries(test_render_blender PRIVATE goldbridge_test_support goldbridge_export_render
  goldbridge_import_mdl goldbridge_export_bmp goldbridge_import_image GTest::gtest_main)
gtest_discover_tests(test_render_blender WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
  DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900 ENVIRONMENT "GOLDBRIDGE_CLI=$<TARGET_FILE:goldbridge>")
gb_test_code(test_render_blender)
add_dependencies(test_render_blender goldbridge)

# `goldbridge render` and `-- sheet`: bytes, options, pictures of every corpus model.
gb_add_test(NAME test_render SOURCES render_test.cpp render_sheet_test.cpp render_fixture.cpp LIBS
                goldbridge_export_bmp goldbridge_import_image)
    add_dependencies(test_render goldbridge)

# The software renderer alone (no process start-up, no model read), for run.sh's figures.
add_executable(render_model render_model.cpp)
target_link_libraries(render_model PRIVATE goldbridge_import_mdl goldbridge_export_render)

# goldbridge convert's MDL -> glTF pipeline in a process that links only what it needs, so that
# run.sh can time the conversion apart from the goldbridge command's start-up.
add_executable(convert_pipeline convert_pipeline.cpp)
target_link_libraries(convert_pipeline PRIVATE goldbridge_import_mdl goldbridge_export_gltf)

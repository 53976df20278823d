# glTF 2.0 reader (.glb, .gltf with .bin / embedded / data: URIs) into the neutral scene.
find_package(TinyGLTF REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

add_library(goldbridge_import_gltf STATIC
  gltf_accessors.cpp
  gltf_depth.cpp
  gltf_animations.cpp
  gltf_game_data.cpp
  gltf_images.cpp
  gltf_load.cpp
  gltf_materials.cpp
  gltf_meshes.cpp
  gltf_morph_colors.cpp
  gltf_nodes.cpp
  gltf_reader.cpp
  gltf_skeleton.cpp
  gltf_up_axis.cpp
)
target_link_libraries(goldbridge_import_gltf PUBLIC goldbridge_core
  PRIVATE goldbridge_import_image TinyGLTF::TinyGLTF nlohmann_json::nlohmann_json)

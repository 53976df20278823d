# glTF 2.0 writer (.glb or .gltf + .bin + PNGs) for the neutral scene.
find_package(PNG REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)

add_library(goldbridge_export_gltf STATIC
  gltf_animations.cpp
  gltf_container.cpp
  gltf_document.cpp
  gltf_extras.cpp
  gltf_json_text.cpp
  gltf_json_writer.cpp
  gltf_materials.cpp
  gltf_meshes.cpp
  gltf_png.cpp
  gltf_poses.cpp
  gltf_skeleton.cpp
  gltf_writer.cpp
)
target_link_libraries(goldbridge_export_gltf PUBLIC goldbridge_core
  PRIVATE PNG::PNG nlohmann_json::nlohmann_json Threads::Threads)

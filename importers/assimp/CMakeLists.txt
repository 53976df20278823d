# OBJ, FBX, DAE (whatever Assimp reads) into the neutral scene; textures through the image
# reader (OpenImageIO).
find_package(assimp CONFIG REQUIRED)

add_library(goldbridge_import_assimp STATIC
  assimp_animations.cpp
  assimp_frame.cpp
  assimp_load.cpp
  assimp_materials.cpp
  assimp_meshes.cpp
  assimp_nodes.cpp
  assimp_reader.cpp
  assimp_skeleton.cpp
)
target_link_libraries(goldbridge_import_assimp PUBLIC goldbridge_core
  PRIVATE goldbridge_import_image assimp::assimp)

# OBJ, FBX, DAE (whatever Assimp reads) into the neutral scene; textures through the image
# reader (OpenImageIO).
#
# libassimp itself, not the assimp::assimp target: the target also makes libdraco a direct
# dependency, and libdraco carries (and exports) its own copy of tinygltf. Loaded before
# Debian's libtinygltf it captures read_gltf's tinygltf calls in every program linking both
# importers ("one or more FS callback not set"). As libassimp's own dependency it is loaded
# after every direct one, so libtinygltf's symbols win.
find_library(GOLDBRIDGE_ASSIMP_LIBRARY NAMES assimp REQUIRED)

add_library(goldbridge_import_assimp STATIC
  assimp_animations.cpp
  assimp_frame.cpp
  assimp_guard.cpp
  assimp_load.cpp
  assimp_materials.cpp
  assimp_meshes.cpp
  fbx_ascii_check.cpp
  fbx_binary_check.cpp
  assimp_nodes.cpp
  assimp_reader.cpp
  assimp_skeleton.cpp
)
target_link_libraries(goldbridge_import_assimp PUBLIC goldbridge_core
  PRIVATE goldbridge_import_image ${GOLDBRIDGE_ASSIMP_LIBRARY})

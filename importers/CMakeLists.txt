# One folder per format; each folder is one library. Listed by name: a missing folder is a
# configure error, not an importer silently left out.
foreach(dir IN ITEMS assimp bmp gltf image mdl qc smd)
  add_subdirectory(${dir})
endforeach()

# One folder per format; each folder is one library. Listed by name: a missing folder is a
# configure error, not an exporter silently left out.
foreach(dir IN ITEMS bmp gltf mdl qc render smd)
  add_subdirectory(${dir})
endforeach()

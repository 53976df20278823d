# Binary layouts shared by an importer and an exporter of the same format.
foreach(dir IN ITEMS mdl)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()

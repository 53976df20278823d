# Benchmarks: executables that print figures; never run by CTest. One folder per area, each
# with its own CMakeLists.txt (add_executable + the libraries it needs).
file(GLOB bench_dirs LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*)
list(SORT bench_dirs)
foreach(dir IN LISTS bench_dirs)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()

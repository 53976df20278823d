# Benchmarks: executables that print figures; never run by CTest. One folder per area, each
# with its own CMakeLists.txt (add_executable + the libraries it needs).
foreach(dir IN ITEMS compile convert palette rebind render smd)
  add_subdirectory(${dir})
endforeach()

# Benchmarks: plain executables that print figures; never run by CTest.
file(GLOB bench_sources ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(SORT bench_sources)
foreach(src IN LISTS bench_sources)
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE goldbridge_all)
endforeach()

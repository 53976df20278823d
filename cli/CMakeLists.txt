add_executable(goldbridge main.cpp)
target_link_libraries(goldbridge PRIVATE goldbridge_all)

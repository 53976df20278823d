gb_add_test(NAME test_core
  SOURCES child_process_test.cpp coordinates_test.cpp math_test.cpp files_test.cpp
    hostile_files_test.cpp
    linear_movement_test.cpp
  LIBS goldbridge_core)

# The child process of every Assimp import (importers/assimp/assimp_guard.h): the hidden
# command, the guard's wiring, a threaded caller and batch -j 2 through the real command.
gb_add_test(NAME test_assimp_guard SOURCES assimp_guard_test.cpp
  LIBS goldbridge_import_assimp goldbridge_core)
add_dependencies(test_assimp_guard goldbridge)

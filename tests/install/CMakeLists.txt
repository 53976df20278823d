# Issue #16: `goldbridge --version`, the installed tree (cmake --install, then moved) and the
# Debian package (scripts/make-deb.sh, unpacked into a scratch root) running on the demo input.
gb_add_test(NAME test_install
  SOURCES
    install_test.cpp
    version_test.cpp
)
target_compile_definitions(test_install PRIVATE
  GOLDBRIDGE_TEST_CMAKE="${CMAKE_COMMAND}"
  GOLDBRIDGE_TEST_VERSION="${PROJECT_VERSION}")
add_dependencies(test_install goldbridge goldbridge_man)

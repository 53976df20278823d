find_package(nlohmann_json REQUIRED)
gb_add_test(NAME test_batch SOURCES batch_test.cpp batch_links_test.cpp batch_test_support.cpp LIBS nlohmann_json::nlohmann_json)
add_dependencies(test_batch goldbridge)

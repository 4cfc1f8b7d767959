# Test support: exact solutions and analysis shared by the tests.
add_library(shard_test_support INTERFACE)
target_include_directories(shard_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(shard_test_support INTERFACE Shard::solver)

# Test support: exact solutions and analysis shared by the tests.
add_library(shard_test_support STATIC)
target_include_directories(shard_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(shard_test_support PUBLIC Shard::solver PRIVATE shard_compile_options)
include(sources.cmake OPTIONAL)

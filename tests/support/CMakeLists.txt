# Test support: exact solutions and analysis shared by the tests.
add_library(shard_test_support STATIC
  exact_riemann.cpp
  shock_tube_analysis.cpp
)
target_include_directories(shard_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(shard_test_support PUBLIC Shard::solver PRIVATE shard_compile_options)

# Unit tests of the test support itself.
shard_add_test(test_exact_riemann SOURCES test_exact_riemann.cpp LABELS unit)

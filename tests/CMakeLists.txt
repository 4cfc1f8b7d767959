# Unit tests mirror the source tree (tests/solver/<module>); verification tests run real cases.
include(GoogleTest)

# shard_add_test(NAME SOURCES... [LABELS l...]): one GoogleTest executable registered with ctest.
function(shard_add_test name)
  cmake_parse_arguments(arg "" "" "SOURCES;LABELS;LIBRARIES" ${ARGN})
  add_executable(${name} ${arg_SOURCES} ${arg_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE Shard::solver Shard::preprocessor shard_test_support GTest::gtest_main
    shard_compile_options ${arg_LIBRARIES})
  # Where the sample cases are when a test binary runs outside ctest (the build tree only).
  target_compile_definitions(${name} PRIVATE SHARD_DEFAULT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 TEST_PREFIX "${name}."
    PROPERTIES LABELS "${arg_LABELS}" ENVIRONMENT "SHARD_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
      ${SHARD_TEST_THREADS_PROPERTY})
endfunction()

add_subdirectory(support)
add_subdirectory(solver)
add_subdirectory(verification)
add_subdirectory(preprocessor)
add_subdirectory(cli)
add_subdirectory(paraview-plugin)

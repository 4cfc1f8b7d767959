# Result files: writer, reader, `shard info`, CSV export.
shard_add_test(test_result_io
  SOURCES test_result_writer.cpp test_result_summary.cpp test_csv_export.cpp
  LABELS unit)

# The XDMF sidecar in stock ParaView: write small 1D/2D/3D results, then open them with pvpython.
# Skipped (SKIP_RETURN_CODE 77) where pvpython is not installed.
set(SHARD_PVPYTHON /usr/bin/pvpython CACHE FILEPATH "pvpython for the ParaView checks of results")
add_executable(write_sample_result write_sample_result.cpp)
target_link_libraries(write_sample_result PRIVATE Shard::solver shard_compile_options)
set(xdmf_samples ${CMAKE_CURRENT_BINARY_DIR}/xdmf_samples)
add_test(NAME result_io_write_xdmf_samples COMMAND write_sample_result ${xdmf_samples})
set_tests_properties(result_io_write_xdmf_samples PROPERTIES
  FIXTURES_SETUP result_xdmf_samples LABELS paraview)
add_test(NAME result_io_xdmf_in_paraview
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/run_pvpython.sh ${SHARD_PVPYTHON}
    ${CMAKE_CURRENT_SOURCE_DIR}/check_xdmf.py
    ${xdmf_samples}/sample1d.xdmf ${xdmf_samples}/sample2d.xdmf ${xdmf_samples}/sample3d.xdmf)
set_tests_properties(result_io_xdmf_in_paraview PROPERTIES
  FIXTURES_REQUIRED result_xdmf_samples SKIP_RETURN_CODE 77 LABELS paraview TIMEOUT 120)

# Damage done to result files on purpose (result_corruption.hpp), for the readers' checks here
# and in tests/cli.
add_library(shard_result_corruption STATIC result_corruption.cpp)
target_link_libraries(shard_result_corruption PUBLIC Shard::result_reader PRIVATE shard_compile_options)
target_include_directories(shard_result_corruption PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

# The readers' checks on a real result damaged in one way per test.
shard_add_test(test_result_checks
  SOURCES test_result_checks.cpp
  LABELS unit
  LIBRARIES shard_result_corruption)

# The FE parts of a real result read through ResultFile, intact and damaged.
shard_add_test(test_fe_result_reader
  SOURCES test_fe_result_reader.cpp
  LABELS unit
  LIBRARIES shard_result_corruption)

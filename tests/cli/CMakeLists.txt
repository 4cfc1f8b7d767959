# End-to-end tests of the `shard` command line.
add_test(NAME cli_end_to_end
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/test_cli.sh $<TARGET_FILE:shard> ${PROJECT_SOURCE_DIR}
    ${CMAKE_CURRENT_BINARY_DIR}/work)
set_tests_properties(cli_end_to_end PROPERTIES LABELS "cli" TIMEOUT 300)

# Damaged results (tests/solver/io/result_corruption.hpp makes the faults) and the provenance of
# a result, through the command line.
add_executable(corrupt_result corrupt_result.cpp)
target_link_libraries(corrupt_result PRIVATE shard_result_corruption shard_compile_options)
add_test(NAME cli_result_integrity
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/test_result_integrity.sh $<TARGET_FILE:shard>
    $<TARGET_FILE:corrupt_result> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/integrity)
set_tests_properties(cli_result_integrity PROPERTIES LABELS "cli" TIMEOUT 300)

# Ensembles of flaw draws (shard run --seeds, shard fragments over several results).
add_test(NAME cli_ensemble
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/test_ensemble.sh $<TARGET_FILE:shard> ${PROJECT_SOURCE_DIR}
    ${CMAKE_CURRENT_BINARY_DIR}/ensemble)
set_tests_properties(cli_ensemble PROPERTIES LABELS "cli" TIMEOUT 300)

# `shard run --dry-run` and the memory check of `shard run` and `shard fill`.
add_test(NAME cli_dry_run
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/test_dry_run.sh $<TARGET_FILE:shard> ${PROJECT_SOURCE_DIR}
    ${CMAKE_CURRENT_BINARY_DIR}/dry-run)
set_tests_properties(cli_dry_run PROPERTIES LABELS "cli" TIMEOUT 120)
# `shard fill --symmetry-plane`: a relaxed sphere's half and quarter, and the refusals.
add_test(NAME cli_fill_symmetry
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/test_fill_symmetry.sh $<TARGET_FILE:shard>
    ${CMAKE_CURRENT_BINARY_DIR}/fill-symmetry)
set_tests_properties(cli_fill_symmetry PROPERTIES LABELS "cli" TIMEOUT 120)
# How a run ends (guards, interrupts) and its status in the result, through the command line.
add_test(NAME cli_run_status
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/test_run_status.sh $<TARGET_FILE:shard>
    ${CMAKE_CURRENT_BINARY_DIR}/run_status)
set_tests_properties(cli_run_status PROPERTIES LABELS "cli" TIMEOUT 300)

# Checkpoints and restart (shard run --restart, shard resume): bit-identity through the CLI, the
# refusals, and a result killed with SIGKILL at five random moments.
add_test(NAME cli_restart
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/test_restart.sh $<TARGET_FILE:shard> ${PROJECT_SOURCE_DIR}
    ${CMAKE_CURRENT_BINARY_DIR}/restart)
set_tests_properties(cli_restart PROPERTIES LABELS "cli" TIMEOUT 180)
add_test(NAME cli_sigkill
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/test_sigkill.sh $<TARGET_FILE:shard> ${PROJECT_SOURCE_DIR}
    ${CMAKE_CURRENT_BINARY_DIR}/sigkill)
set_tests_properties(cli_sigkill PROPERTIES LABELS "cli" TIMEOUT 300)
# Ctrl-C during a run with checkpoints, then shard resume: the result equals an uninterrupted one.
add_test(NAME cli_interrupt_restart
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/test_interrupt_restart.sh $<TARGET_FILE:shard>
    ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/interrupt_restart)
set_tests_properties(cli_interrupt_restart PROPERTIES LABELS "cli" TIMEOUT 300)
# The [output] section: the diagnostics interval, the field selection, the tables as CSV and the
# summary's momentum balance.
add_test(NAME cli_output_section
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/test_output_section.sh $<TARGET_FILE:shard>
    ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/output_section)
set_tests_properties(cli_output_section PROPERTIES LABELS "cli" TIMEOUT 120)
# `shard run --progress json`: the JSON Lines stream of docs/progress-stream.md.
add_test(NAME cli_progress_json
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/test_progress_json.sh $<TARGET_FILE:shard>
    ${CMAKE_CURRENT_BINARY_DIR}/progress_json)
set_tests_properties(cli_progress_json PROPERTIES LABELS "cli" TIMEOUT 300)
shard_limit_test_threads()

# An FE body's mesh and fields in the result, `shard info` and the sidecar in stock ParaView.
add_test(NAME cli_fe_result
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/test_fe_result.sh $<TARGET_FILE:shard> ${PROJECT_SOURCE_DIR}
    ${CMAKE_CURRENT_BINARY_DIR}/fe-result /usr/bin/pvpython)
set_tests_properties(cli_fe_result PROPERTIES LABELS "cli" TIMEOUT 120)
# A run that its stop criterion ([run].stop_when) ends, and one it does not, through the command line.
add_test(NAME cli_stop_when
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/test_stop_when.sh $<TARGET_FILE:shard>
    ${CMAKE_CURRENT_BINARY_DIR}/stop_when)
set_tests_properties(cli_stop_when PROPERTIES LABELS "cli" TIMEOUT 120)

# Every sample is also a test: each runs through the command line at a resolution that fits CI
# (the shock tubes at their own resolution: they take about a second). The verification tests in
# tests/verification check the numbers; these check that the sample runs end to end.
function(shard_add_sample_test name case_file)
  add_test(NAME sample_${name}
    COMMAND shard run ${CMAKE_CURRENT_SOURCE_DIR}/${case_file}
      -o ${CMAKE_CURRENT_BINARY_DIR}/${name} --overwrite --quiet)
  set_tests_properties(sample_${name} PROPERTIES LABELS "sample" TIMEOUT 600)
endfunction()

shard_add_sample_test(shock_tube_sod shock-tube/sod.toml)
shard_add_sample_test(shock_tube_mild shock-tube/mild.toml)
shard_add_sample_test(shock_tube_monaghan_gingold shock-tube/monaghan-gingold.toml)

# Tests of the ParaView plugin (paraview-plugin/), label "plugin": the reader and the filters
# against the solver's own view of the exploding-cylinder sample (test_reader.py), a picture of
# its fragments and cracks rendered with tools/render.py under xvfb-run (test_render.sh), the FE
# parts of an FE result against its sidecar (test_fe_parts.sh), and the plugin's standalone build. Without ParaView (or xvfb-run) one test says so and is skipped.
find_program(SHARD_PVPYTHON pvpython)
find_program(SHARD_XVFB_RUN xvfb-run)
if(NOT TARGET ShardPlugin OR NOT SHARD_PVPYTHON OR NOT SHARD_XVFB_RUN)
  add_test(NAME plugin_skipped COMMAND sh -c
    "echo 'ParaView 5.11 (the plugin, pvpython) or xvfb-run not found: the plugin tests are skipped'; exit 77")
  set_tests_properties(plugin_skipped PROPERTIES LABELS "plugin" SKIP_RETURN_CODE 77)
  return()
endif()

set(result ${PROJECT_BINARY_DIR}/samples/exploding_cylinder/exploding-cylinder.h5)
add_test(NAME plugin_reader
  COMMAND ${SHARD_PVPYTHON} --force-offscreen-rendering
    ${CMAKE_CURRENT_SOURCE_DIR}/test_reader.py $<TARGET_FILE:ShardPlugin> ${result}
    $<TARGET_FILE:shard>)
add_test(NAME plugin_render
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/test_render.sh ${SHARD_PVPYTHON} ${SHARD_XVFB_RUN}
    $<TARGET_FILE:ShardPlugin> ${result} ${PROJECT_SOURCE_DIR}
    ${CMAKE_CURRENT_BINARY_DIR}/exploding-cylinder-fragments.png)
set_tests_properties(plugin_reader plugin_render PROPERTIES
  LABELS "plugin" TIMEOUT 300 FIXTURES_REQUIRED exploding_cylinder_result)

# Damaged results (tests/cli/corrupt_result): the reader reports each through vtkErrorMacro,
# naming the dataset, and pvpython survives.
add_test(NAME plugin_damaged_file
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/test_damaged_file.sh ${SHARD_PVPYTHON}
    $<TARGET_FILE:ShardPlugin> $<TARGET_FILE:shard> $<TARGET_FILE:corrupt_result>
    ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/damaged)
set_tests_properties(plugin_damaged_file PROPERTIES LABELS "plugin" TIMEOUT 300)

# FE parts (output 3) against the XDMF sidecar, at two steps, and a damaged mesh reported.
add_test(NAME plugin_fe_parts
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/test_fe_parts.sh ${SHARD_PVPYTHON}
    $<TARGET_FILE:ShardPlugin> $<TARGET_FILE:shard> $<TARGET_FILE:corrupt_result>
    ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/fe_parts)
set_tests_properties(plugin_fe_parts PROPERTIES LABELS "plugin" TIMEOUT 300)

# The plugin builds on its own too (paraview-plugin/CMakeLists.txt as the top level).
add_test(NAME plugin_standalone_build
  COMMAND sh -c "rm -rf standalone && \
    '${CMAKE_COMMAND}' -S '${PROJECT_SOURCE_DIR}/paraview-plugin' -B standalone -G Ninja \
      -DCMAKE_BUILD_TYPE=Release > configure.log && \
    '${CMAKE_COMMAND}' --build standalone > build.log && \
    test -f standalone/lib/paraview-5.11/plugins/ShardPlugin/ShardPlugin.so && \
    echo 'standalone build: standalone/lib/paraview-5.11/plugins/ShardPlugin/ShardPlugin.so'"
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(plugin_standalone_build PROPERTIES LABELS "plugin" TIMEOUT 900)
shard_limit_test_threads()

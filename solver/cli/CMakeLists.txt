# The `shard` command line.
add_executable(shard main.cpp run_command.cpp ensemble_command.cpp interrupt_signals.cpp
  fill_command.cpp materials_command.cpp dry_run.cpp restart.cpp)
target_link_libraries(shard PRIVATE Shard::solver Shard::case Shard::preprocessor CLI11::CLI11
  shard_compile_options)
install(TARGETS shard RUNTIME DESTINATION bin)

# The version and the git commit for `shard --version` and the results' provenance, taken when
# CMake configures the build: `git describe --always --dirty` of this source tree, or "unknown"
# when it is not a git checkout of its own (a source archive, even one unpacked inside another
# repository). Re-run CMake after committing for the header to follow.
set(SHARD_GIT_COMMIT unknown)
find_package(Git QUIET)
if(GIT_FOUND)
  execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse --show-toplevel
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} OUTPUT_VARIABLE shard_git_toplevel
    RESULT_VARIABLE shard_git_result OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  if(shard_git_result EQUAL 0)
    file(REAL_PATH "${shard_git_toplevel}" shard_git_toplevel)
    file(REAL_PATH "${PROJECT_SOURCE_DIR}" shard_source_dir)
  endif()
  if(shard_git_result EQUAL 0 AND shard_git_toplevel STREQUAL shard_source_dir)
    execute_process(COMMAND ${GIT_EXECUTABLE} describe --always --dirty
      WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} OUTPUT_VARIABLE shard_git_commit
      RESULT_VARIABLE shard_git_result OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
    if(shard_git_result EQUAL 0 AND shard_git_commit)
      set(SHARD_GIT_COMMIT ${shard_git_commit})
    endif()
  endif()
endif()
message(STATUS "Shard ${PROJECT_VERSION}, commit ${SHARD_GIT_COMMIT}")
configure_file(shard_version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/shard_version.hpp @ONLY)
target_include_directories(shard PRIVATE ${CMAKE_CURRENT_BINARY_DIR})

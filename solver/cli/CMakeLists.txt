# The `shard` command line.
add_executable(shard main.cpp run_command.cpp fill_command.cpp materials_command.cpp)
target_link_libraries(shard PRIVATE Shard::solver Shard::case Shard::preprocessor CLI11::CLI11
  shard_compile_options)
install(TARGETS shard RUNTIME DESTINATION bin)

# Warnings and optimisation flags shared by every Shard target: link shard_compile_options.
add_library(shard_compile_options INTERFACE)
target_compile_options(shard_compile_options INTERFACE
  $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wpedantic -Wno-maybe-uninitialized>)
if(SHARD_NATIVE)
  target_compile_options(shard_compile_options INTERFACE -march=native)
endif()

# Google Benchmark programs: throughput in particle-steps per second (docs/architecture.md, "Performance rules").
# Run: build/release/bench/shard_bench --benchmark_counters_tabular=true
add_executable(shard_bench bench_neighbours.cpp bench_step.cpp bench_contact.cpp
  bench_stress_point.cpp bench_total_lagrangian.cpp bench_memory_bandwidth.cpp bench_hex_solid.cpp
  bench_constraint_work.cpp
  gas_lattice.hpp)
target_link_libraries(shard_bench PRIVATE Shard::solver Shard::preprocessor
  benchmark::benchmark_main shard_compile_options)

# Google Benchmark programs: throughput in particle-steps per second (DESIGN.md section 4).
# Run: build/release/bench/shard_bench --benchmark_counters_tabular=true
add_executable(shard_bench bench_neighbours.cpp bench_step.cpp bench_contact.cpp
  bench_stress_point.cpp bench_total_lagrangian.cpp gas_lattice.hpp)
target_link_libraries(shard_bench PRIVATE Shard::solver Shard::preprocessor
  benchmark::benchmark_main shard_compile_options)

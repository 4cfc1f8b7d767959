shard_add_test(test_simulation SOURCES test_simulation.cpp LABELS unit)
shard_add_test(test_symmetry_planes SOURCES test_symmetry_planes.cpp LABELS unit)
shard_add_test(test_periodic_boundaries SOURCES test_periodic_boundaries.cpp LABELS unit)
shard_add_test(test_run_guards SOURCES test_run_guards.cpp LABELS unit)

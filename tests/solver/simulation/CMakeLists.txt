shard_add_test(test_simulation SOURCES test_simulation.cpp LABELS unit)
shard_add_test(test_symmetry_planes SOURCES test_symmetry_planes.cpp LABELS unit)

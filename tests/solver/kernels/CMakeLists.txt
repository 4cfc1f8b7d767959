shard_add_test(test_kernel SOURCES test_kernel.cpp LABELS unit)
shard_add_test(test_lattice_moments SOURCES test_lattice_moments.cpp LABELS unit)

shard_add_test(test_particles SOURCES test_particles.cpp LABELS unit)

shard_add_test(test_simulation SOURCES test_simulation.cpp LABELS unit)

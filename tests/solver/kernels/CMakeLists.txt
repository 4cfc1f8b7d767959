shard_add_test(test_kernel SOURCES test_kernel.cpp LABELS unit)

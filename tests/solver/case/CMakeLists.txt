shard_add_test(test_case_reader SOURCES test_case_reader.cpp LABELS unit)
shard_add_test(test_nearest_key SOURCES test_nearest_key.cpp LABELS unit)

shard_add_test(test_nearest_key SOURCES test_nearest_key.cpp LABELS unit)
shard_add_test(test_name_table SOURCES test_name_table.cpp LABELS unit)
shard_add_test(test_extent_units SOURCES test_extent_units.cpp LABELS unit)

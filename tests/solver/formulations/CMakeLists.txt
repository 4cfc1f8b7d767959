shard_add_test(test_standard_sph SOURCES test_standard_sph.cpp LABELS unit)
shard_add_test(test_cnsph SOURCES test_cnsph.cpp LABELS unit)

shard_add_test(test_standard_sph SOURCES test_standard_sph.cpp LABELS unit)
shard_add_test(test_cnsph SOURCES test_cnsph.cpp LABELS unit)
shard_add_test(test_total_lagrangian SOURCES test_total_lagrangian.cpp LABELS unit)
shard_add_test(test_moving_referential SOURCES test_moving_referential.cpp LABELS unit)

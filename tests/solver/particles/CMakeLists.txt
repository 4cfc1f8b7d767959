shard_add_test(test_particles SOURCES test_particles.cpp LABELS unit)
shard_add_test(test_material_fields SOURCES test_material_fields.cpp LABELS unit)

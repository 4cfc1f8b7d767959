shard_add_test(test_hexahedron SOURCES test_hexahedron.cpp LABELS unit)
shard_add_test(test_hex_solid SOURCES test_hex_solid.cpp LABELS unit)
shard_add_test(test_quadrilateral SOURCES test_quadrilateral.cpp LABELS unit)
shard_add_test(test_hex_solid_constraints SOURCES test_hex_solid_constraints.cpp LABELS unit)

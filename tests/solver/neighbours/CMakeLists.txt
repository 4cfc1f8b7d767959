shard_add_test(test_neighbour_search SOURCES test_neighbour_search.cpp LABELS unit)
shard_add_test(test_bond_list SOURCES test_bond_list.cpp LABELS unit)

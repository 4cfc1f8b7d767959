# Sources of the case module of Shard::solver.
target_sources(shard_solver PRIVATE
  case_error.cpp
  boundary_reader.cpp
  case_reader.cpp
  contact_reader.cpp
  detonation_reader.cpp
  initial_crack_reader.cpp
  material_reader.cpp
  shape_reader.cpp
  table_reader.cpp
)

# Sources of the case module of Shard::solver.
target_sources(shard_solver PRIVATE
  case_error.cpp
  case_reader.cpp
  nearest_key.cpp
)

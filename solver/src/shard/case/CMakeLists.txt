# Sources of the case module of Shard::solver.

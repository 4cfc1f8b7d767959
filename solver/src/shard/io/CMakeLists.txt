# Sources of the io module of Shard::solver.

# Sources of the io module of Shard::solver: result files (HDF5 + XDMF sidecar), their reader,
# `shard info` and `shard export` (docs/results.md). The reader is its own small library, which
# the ParaView plugin links too (cmake/ShardResultReader.cmake).
include(${PROJECT_SOURCE_DIR}/cmake/ShardResultReader.cmake)
shard_add_result_reader(${PROJECT_SOURCE_DIR}/solver/src)
target_link_libraries(shard_solver PUBLIC shard_result_reader)
target_sources(shard_solver PRIVATE
  xdmf_sidecar.cpp
  result_writer.cpp
  result_summary.cpp
  csv_export.cpp
  fragment_report.cpp
  checkpoint_file.cpp
  checkpoint_writer.cpp
)

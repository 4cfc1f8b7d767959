# shard_result_reader: reads shard-result files through the file format alone (docs/results.md).
# The solver links it, and so does the ParaView plugin, which must not link the whole solver (it
# runs inside ParaView's process, beside ParaView's own HDF5 and VTK). Included by the solver's
# io module and by a standalone build of paraview-plugin/, so that both compile the same sources.
#
#   shard_add_result_reader(SOURCE_DIR)   SOURCE_DIR: the solver's src/ folder
function(shard_add_result_reader source_dir)
  if(TARGET shard_result_reader)
    return()
  endif()
  add_library(shard_result_reader STATIC
    ${source_dir}/shard/io/hdf5_support.cpp
    ${source_dir}/shard/io/hdf5_superblock.cpp
    ${source_dir}/shard/io/hdf5_object_headers.cpp
    ${source_dir}/shard/io/result_format.cpp
    ${source_dir}/shard/io/result_file.cpp
    ${source_dir}/shard/io/result_checks.cpp)
  add_library(Shard::result_reader ALIAS shard_result_reader)
  # Position independent: it is linked into the plugin's shared library.
  set_target_properties(shard_result_reader PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_compile_features(shard_result_reader PUBLIC cxx_std_20)
  target_include_directories(shard_result_reader PUBLIC ${source_dir})
  target_link_libraries(shard_result_reader PUBLIC HDF5::HDF5)
  if(TARGET shard_compile_options)
    target_link_libraries(shard_result_reader PRIVATE shard_compile_options)
  endif()
endfunction()

# vtkShardReader: shard-result files (docs/results.md) through Shard's own result reader.
vtk_module_add_module(ShardReaders
  FORCE_STATIC
  CLASSES vtkShardReader)
vtk_module_link(ShardReaders PRIVATE shard_result_reader)
paraview_add_server_manager_xmls(XMLS ShardReader.xml)

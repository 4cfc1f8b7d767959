# The ShardPlugin: the reader module and the filter module, with their server-manager XML.
paraview_add_plugin(ShardPlugin
  VERSION "${PROJECT_VERSION}"
  MODULES ShardReaders ShardFilters
  MODULE_FILES
    "${CMAKE_CURRENT_SOURCE_DIR}/Readers/vtk.module"
    "${CMAKE_CURRENT_SOURCE_DIR}/Filters/vtk.module"
  XML_DOCUMENTATION OFF)

# ParaView 5.11 plugin (reader for Shard results, crack and fragment filters): issue 7.
# For now this entry point only finds ParaView and reports it; nothing is built yet.
find_package(ParaView 5.11 QUIET)
set_package_properties(ParaView PROPERTIES TYPE OPTIONAL
  PURPOSE "ParaView reader plugin (paraview-plugin/)")
if(NOT ParaView_FOUND)
  message(STATUS "ParaView 5.11 not found: the ParaView plugin is not built")
endif()

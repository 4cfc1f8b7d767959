# Qt 5 GUI with an embedded VTK view (ParaView's bundled VTK, see shared/TOOLCHAIN.md).
# For now this entry point only finds Qt 5 and reports it; nothing is built yet.
find_package(Qt5 5.15 QUIET COMPONENTS Widgets Test)
set_package_properties(Qt5 PROPERTIES TYPE OPTIONAL PURPOSE "Qt 5 GUI (gui/)")
if(NOT Qt5_FOUND)
  message(STATUS "Qt 5 not found: the GUI is not built")
endif()

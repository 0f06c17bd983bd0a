# The ParaView plugin: the filter modules built a second time, against the VTK that ParaView
# bundles (Debian's paraview-dev 5.11 carries its own VTK, so they cannot share the top-level
# build), client-server wrapped, with server-manager XML proxies so that the chain can be built
# in the Pipeline Browser or from pvpython. The top-level project builds this one as an external
# project when RAPIDANATOMY_PARAVIEW_PLUGIN is on; it can also be configured on its own.
cmake_minimum_required(VERSION 3.16)
project(RapidAnatomyParaView
  VERSION 0.1.0
  DESCRIPTION "RapidAnatomy's filters as a ParaView plugin"
  LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()
set(BUILD_SHARED_LIBS ON)
include(GNUInstallDirs)

set(RAPIDANATOMY_PARAVIEW_PYTHON_ROOT "" CACHE PATH
  "Where python3-paraview is unpacked (dpkg-deb -x) when it cannot be installed beside python3-vtk9")
if (RAPIDANATOMY_PARAVIEW_PYTHON_ROOT)
  include("${CMAKE_CURRENT_SOURCE_DIR}/RapidAnatomyParaViewPrefix.cmake")
endif ()
# Only what a server-side plugin of filters needs: asking for everything would pull in the
# development packages of ParaView's GUI, MPI and readers (Qt, HDF5, GDAL, ...).
find_package(ParaView 5.10 REQUIRED COMPONENTS RemotingCore RemotingServerManager)
# The VTK modules the filter modules depend on, from ParaView's own VTK.
find_package(VTK REQUIRED
  COMPONENTS CommonCore CommonDataModel CommonExecutionModel CommonMath CommonMisc CommonSystem
    CommonTransforms FiltersCore IOCore IOGeometry IOImage IOPLY IOXML
  PATHS "${ParaView_DIR}/vtk" NO_DEFAULT_PATH)
if (NOT PARAVIEW_USE_PYTHON)
  message(STATUS "RapidAnatomy plugin: this ParaView has no Python; pvpython cannot test it")
endif ()

get_filename_component(RAPIDANATOMY_SOURCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../.." ABSOLUTE)
include("${RAPIDANATOMY_SOURCE_DIR}/cmake/RapidAnatomyDependencies.cmake")

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")

paraview_plugin_scan(
  PLUGIN_FILES "${CMAKE_CURRENT_SOURCE_DIR}/Plugin/paraview.plugin"
  PROVIDES_PLUGINS rapidanatomy_plugins
  ENABLE_BY_DEFAULT ON)
# The plugin lands in lib/paraview-X.Y/plugins/RapidAnatomy/, where ParaView's own plugins are;
# PV_PLUGIN_PATH or LoadPlugin() finds it in a build tree.
paraview_plugin_build(
  PLUGINS ${rapidanatomy_plugins}
  RUNTIME_DESTINATION "${CMAKE_INSTALL_BINDIR}"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  LIBRARY_SUBDIRECTORY "paraview-${ParaView_VERSION_MAJOR}.${ParaView_VERSION_MINOR}/plugins"
  PLUGINS_FILE_NAME "rapidanatomy.paraview.xml"
  INSTALL_HEADERS OFF)

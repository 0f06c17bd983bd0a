cmake_minimum_required(VERSION 3.16)
project(RapidAnatomy
  VERSION 0.1.0
  DESCRIPTION "Patient-specific anatomical models from CT: segmentation, reconstruction, mesh processing, rendering"
  LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()

include(GNUInstallDirs)
# Shared libraries: the Python wrapping and the ParaView plugin load the modules at run time.
option(BUILD_SHARED_LIBS "Build the modules as shared libraries" ON)
include(CTest)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
# Installed tools find the module libraries next to them.
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")

# Real test data lives beside the project, never inside it (see ../shared/data/README.md).
set(RAPIDANATOMY_DATA_DIR "${CMAKE_SOURCE_DIR}/../shared/data"
  CACHE PATH "Folder of real scans and contours used by the data tests")
if (EXISTS "${RAPIDANATOMY_DATA_DIR}/totalseg-abdomen-3mm/ct.nii.gz")
  set(RAPIDANATOMY_HAVE_DATA ON)
else ()
  set(RAPIDANATOMY_HAVE_DATA OFF)
  message(STATUS "RapidAnatomy: no test data at ${RAPIDANATOMY_DATA_DIR}; data tests are not registered")
endif ()

# Third-party libraries are found once, here, and linked PRIVATE by the modules that use them, so
# none of their types reach a public header.
set(RAPIDANATOMY_VTK_COMPONENTS
  CommonCore CommonDataModel CommonExecutionModel CommonMath CommonTransforms CommonMisc
  FiltersCore FiltersGeneral FiltersModeling FiltersSources ImagingCore ImagingGeneral ImagingStencil
  ImagingMorphological
  IOCore IOXML IOGeometry IOPLY IOLegacy
  RenderingCore RenderingOpenGL2 InteractionStyle InteractionWidgets FiltersTexture IOImage RenderingFreeType RenderingAnnotation)
find_package(VTK 9.1 REQUIRED COMPONENTS ${RAPIDANATOMY_VTK_COMPONENTS}
  OPTIONAL_COMPONENTS WrappingPythonCore Python)
# The filter modules' own dependencies, shared with the ParaView plugin's separate build.
include(cmake/RapidAnatomyDependencies.cmake)
find_package(CLI11 CONFIG REQUIRED)
if (BUILD_TESTING)
  find_package(GTest REQUIRED)
  include(cmake/RapidAnatomyTesting.cmake)
endif ()

vtk_module_find_modules(rapidanatomy_module_files
  "${CMAKE_CURRENT_SOURCE_DIR}/Filters"
  "${CMAKE_CURRENT_SOURCE_DIR}/Rendering")
vtk_module_scan(
  MODULE_FILES ${rapidanatomy_module_files}
  WANT_BY_DEFAULT ON
  PROVIDES_MODULES rapidanatomy_modules
  ENABLE_TESTS "${BUILD_TESTING}")
vtk_module_build(
  MODULES ${rapidanatomy_modules}
  INSTALL_EXPORT RapidAnatomy
  ARCHIVE_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  HEADERS_DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/rapidanatomy"
  CMAKE_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/rapidanatomy"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  RUNTIME_DESTINATION "${CMAKE_INSTALL_BINDIR}"
  VERSION "${PROJECT_VERSION}"
  SOVERSION "0"
  TEST_DIRECTORY_NAME "Testing")

# The Python package: every module wrapped with VTK's own wrapper, importable next to Debian's
# python3-vtk9 as `rapidanatomy` (see the README for PYTHONPATH from a build tree).
option(RAPIDANATOMY_WRAP_PYTHON "Build the rapidanatomy Python package" ON)
if (RAPIDANATOMY_WRAP_PYTHON)
  find_package(Python3 3.9 COMPONENTS Interpreter Development.Module)
  if (TARGET VTK::WrapPython AND TARGET VTK::WrappingPythonCore AND Python3_FOUND)
    vtk_module_python_default_destination(RAPIDANATOMY_PYTHON_DESTINATION)
    vtk_module_wrap_python(
      MODULES ${rapidanatomy_modules}
      TARGET RapidAnatomy::Python
      WRAPPED_MODULES rapidanatomy_wrapped_modules
      INSTALL_HEADERS OFF
      BUILD_STATIC OFF
      PYTHON_PACKAGE "rapidanatomy"
      MODULE_DESTINATION "${RAPIDANATOMY_PYTHON_DESTINATION}"
      LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}")
    set(rapidanatomy_python_imports "")
    foreach (module IN LISTS rapidanatomy_wrapped_modules)
      get_property(library TARGET "${module}" PROPERTY OUTPUT_NAME)
      if (NOT library)
        string(REPLACE "RapidAnatomy::" "RapidAnatomy" library "${module}")
      endif ()
      string(APPEND rapidanatomy_python_imports "from .${library} import *\n")
    endforeach ()
    file(GENERATE
      OUTPUT "${CMAKE_BINARY_DIR}/${RAPIDANATOMY_PYTHON_DESTINATION}/rapidanatomy/__init__.py"
      CONTENT "\"\"\"RapidAnatomy: patient-specific organ models from CT as VTK filters.\"\"\"\nimport vtkmodules.all  # noqa: F401 (VTK's classes first: ours derive from them)\n${rapidanatomy_python_imports}")
    install(FILES "${CMAKE_BINARY_DIR}/${RAPIDANATOMY_PYTHON_DESTINATION}/rapidanatomy/__init__.py"
      DESTINATION "${RAPIDANATOMY_PYTHON_DESTINATION}/rapidanatomy" COMPONENT python)
    set(RAPIDANATOMY_HAVE_PYTHON ON)
    message(STATUS "RapidAnatomy: Python package in ${CMAKE_BINARY_DIR}/${RAPIDANATOMY_PYTHON_DESTINATION}")
  else ()
    set(RAPIDANATOMY_HAVE_PYTHON OFF)
    message(STATUS "RapidAnatomy: VTK's Python wrapping or Python 3 headers missing; no Python package")
  endif ()
endif ()

# A package file for find_package(RapidAnatomy), in the build tree and installed.
set(rapidanatomy_cmake_dir "${CMAKE_INSTALL_LIBDIR}/cmake/rapidanatomy")
configure_file(cmake/RapidAnatomyConfig.cmake.in
  "${CMAKE_BINARY_DIR}/${rapidanatomy_cmake_dir}/RapidAnatomyConfig.cmake" @ONLY)
install(FILES "${CMAKE_BINARY_DIR}/${rapidanatomy_cmake_dir}/RapidAnatomyConfig.cmake"
  DESTINATION "${rapidanatomy_cmake_dir}")

# The ParaView plugin (Modules/ParaView): the filter modules once more against ParaView's own VTK,
# so a separate project, built here as an external project. `make test` switches it on.
option(RAPIDANATOMY_PARAVIEW_PLUGIN "Build the ParaView plugin (needs Debian's paraview-dev)" OFF)
set(RAPIDANATOMY_PARAVIEW_PYTHON_ROOT "" CACHE PATH
  "Where python3-paraview is unpacked (dpkg-deb -x) when it cannot be installed beside python3-vtk9")
if (RAPIDANATOMY_PARAVIEW_PLUGIN)
  include(ExternalProject)
  set(RAPIDANATOMY_PARAVIEW_PLUGIN_DIR "${CMAKE_BINARY_DIR}/paraview-plugin")
  ExternalProject_Add(RapidAnatomyParaViewPlugin
    SOURCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}/Modules/ParaView"
    BINARY_DIR "${RAPIDANATOMY_PARAVIEW_PLUGIN_DIR}"
    CMAKE_ARGS
      "-DCMAKE_BUILD_TYPE=${CMAKE_BUILD_TYPE}"
      "-DCMAKE_C_COMPILER_LAUNCHER=${CMAKE_C_COMPILER_LAUNCHER}"
      "-DCMAKE_CXX_COMPILER_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}"
      "-DRAPIDANATOMY_PARAVIEW_PYTHON_ROOT=${RAPIDANATOMY_PARAVIEW_PYTHON_ROOT}"
    INSTALL_COMMAND ""
    # Its sources are the filter modules': let its own build decide what is out of date.
    BUILD_ALWAYS ON
    USES_TERMINAL_BUILD OFF)
  find_program(RAPIDANATOMY_PVPYTHON pvpython
    HINTS "${RAPIDANATOMY_PARAVIEW_PYTHON_ROOT}/usr/bin" NO_DEFAULT_PATH)
  find_program(RAPIDANATOMY_PVPYTHON pvpython)
  if (NOT RAPIDANATOMY_PVPYTHON)
    message(FATAL_ERROR "RapidAnatomy: RAPIDANATOMY_PARAVIEW_PLUGIN is on but there is no pvpython "
      "(python3-paraview, installed or unpacked in RAPIDANATOMY_PARAVIEW_PYTHON_ROOT) to test it")
  endif ()
  message(STATUS "RapidAnatomy: ParaView plugin in ${RAPIDANATOMY_PARAVIEW_PLUGIN_DIR}, tested with ${RAPIDANATOMY_PVPYTHON}")
endif ()

add_subdirectory(Modules)
if (BUILD_TESTING)
  add_subdirectory(Testing)
endif ()
# libFuzzer targets (make fuzz), or their regression runs in an ordinary build.
option(RAPIDANATOMY_FUZZ "Build the fuzz targets for libFuzzer (clang)" OFF)
if (BUILD_TESTING OR RAPIDANATOMY_FUZZ)
  add_subdirectory(Testing/Fuzz)
endif ()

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
  RenderingCore RenderingOpenGL2 InteractionStyle InteractionWidgets FiltersTexture IOImage RenderingFreeType)
find_package(VTK 9.1 REQUIRED COMPONENTS ${RAPIDANATOMY_VTK_COMPONENTS})
find_package(ITK 5.2 REQUIRED COMPONENTS
  ITKCommon ITKIOImageBase ITKIOGDCM ITKIONIFTI ITKIONRRD ITKIOMeta ITKSmoothing ITKDistanceMap)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc ml)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(TinyGLTF REQUIRED)
find_package(GDCM REQUIRED)
find_package(ZLIB REQUIRED)
find_package(CGAL 5.5 REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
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

# A package file for find_package(RapidAnatomy), in the build tree and installed.
set(rapidanatomy_cmake_dir "${CMAKE_INSTALL_LIBDIR}/cmake/rapidanatomy")
configure_file(cmake/RapidAnatomyConfig.cmake.in
  "${CMAKE_BINARY_DIR}/${rapidanatomy_cmake_dir}/RapidAnatomyConfig.cmake" @ONLY)
install(FILES "${CMAKE_BINARY_DIR}/${rapidanatomy_cmake_dir}/RapidAnatomyConfig.cmake"
  DESTINATION "${rapidanatomy_cmake_dir}")

add_subdirectory(Modules)
if (BUILD_TESTING)
  add_subdirectory(Testing)
endif ()

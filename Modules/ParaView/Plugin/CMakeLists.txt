# The modules that hold pipeline algorithms. RenderingContourEditing (an interactive widget) and
# the render pass of RenderingRealistic are left out: ParaView brings its own views, and its
# render-pass hooks are not VTK's.
set(rapidanatomy_plugin_modules
  RapidAnatomy::FiltersCore
  RapidAnatomy::FiltersIO
  RapidAnatomy::FiltersPhantom
  RapidAnatomy::FiltersReconstruction
  RapidAnatomy::FiltersMeshProcessing
  RapidAnatomy::FiltersSegmentation)
set(rapidanatomy_plugin_module_files
  "${RAPIDANATOMY_SOURCE_DIR}/Filters/Core/vtk.module"
  "${RAPIDANATOMY_SOURCE_DIR}/Filters/IO/vtk.module"
  "${RAPIDANATOMY_SOURCE_DIR}/Filters/Phantom/vtk.module"
  "${RAPIDANATOMY_SOURCE_DIR}/Filters/Reconstruction/vtk.module"
  "${RAPIDANATOMY_SOURCE_DIR}/Filters/MeshProcessing/vtk.module"
  "${RAPIDANATOMY_SOURCE_DIR}/Filters/Segmentation/vtk.module")

paraview_add_plugin(RapidAnatomy
  VERSION "${PROJECT_VERSION}"
  MODULES ${rapidanatomy_plugin_modules}
  MODULE_FILES ${rapidanatomy_plugin_module_files}
  # The modules' own tests belong to the top-level build.
  MODULE_ARGS TEST_DIRECTORY_NAME NONE
  # The XML's <Documentation> is what the Properties panel shows; the compiled Qt help page
  # would need Qt's development packages for no more text.
  XML_DOCUMENTATION OFF
  SERVER_MANAGER_XML
    RapidAnatomySources.xml
    RapidAnatomyFilters.xml
    RapidAnatomyWriters.xml)

add_executable(rapid-anatomy
  main.cxx
  RACommand.cxx
  RACommandInfo.cxx
  RACommandContours.cxx
  RACommandPhantom.cxx
  RACommandDemo.cxx
  RACommandSurface.cxx
  RACommandBuild.cxx
  RACommandMesh.cxx
  RACommandSegment.cxx
  RACommandEdit.cxx
  RACommandExport.cxx
  RACommandView.cxx
  RACommandReport.cxx
  RACommandScene.cxx)
# TotalSegmentator's v2 "total" class names (Apache-2.0), compiled in for `scene --names
# totalsegmentator`.
file(READ "${CMAKE_SOURCE_DIR}/Resources/totalsegmentator-classes.json" RA_TOTALSEGMENTATOR_JSON)
configure_file(vtkRATotalSegmentatorClasses.h.in
  "${CMAKE_CURRENT_BINARY_DIR}/vtkRATotalSegmentatorClasses.h" @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
  "${CMAKE_SOURCE_DIR}/Resources/totalsegmentator-classes.json")
target_include_directories(rapid-anatomy PRIVATE "${CMAKE_CURRENT_BINARY_DIR}")
target_link_libraries(rapid-anatomy PRIVATE
  RapidAnatomy::FiltersCore
  RapidAnatomy::FiltersIO
  RapidAnatomy::FiltersPhantom
  RapidAnatomy::FiltersReconstruction
  RapidAnatomy::FiltersMeshProcessing
  RapidAnatomy::FiltersSegmentation
  RapidAnatomy::RenderingContourEditing
  RapidAnatomy::RenderingRealistic
  RapidAnatomy::RenderingWebViewer
  VTK::InteractionStyle
  VTK::RenderingCore
  VTK::RenderingOpenGL2
  VTK::RenderingFreeType
  VTK::RenderingAnnotation
  VTK::IOCore
  VTK::IOImage
  VTK::IOXML
  VTK::IOGeometry
  VTK::IOPLY
  VTK::IOLegacy
  VTK::CommonCore
  VTK::CommonDataModel
  CLI11::CLI11
  nlohmann_json::nlohmann_json)
target_compile_definitions(rapid-anatomy PRIVATE
  RAPIDANATOMY_VERSION="${PROJECT_VERSION}")
install(TARGETS rapid-anatomy RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")

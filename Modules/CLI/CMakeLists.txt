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
  RACommandView.cxx)
target_link_libraries(rapid-anatomy PRIVATE
  RapidAnatomy::FiltersIO
  RapidAnatomy::FiltersPhantom
  RapidAnatomy::FiltersReconstruction
  RapidAnatomy::FiltersMeshProcessing
  RapidAnatomy::FiltersSegmentation
  RapidAnatomy::RenderingContourEditing
  RapidAnatomy::RenderingRealistic
  VTK::InteractionStyle
  VTK::RenderingCore
  VTK::RenderingOpenGL2
  VTK::RenderingFreeType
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

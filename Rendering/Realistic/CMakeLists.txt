# The look table is compiled in: the library needs no resource file at run time.
file(READ "${CMAKE_CURRENT_SOURCE_DIR}/../../Resources/organ-looks.json" RA_ORGAN_LOOKS_JSON)
configure_file(vtkRAOrganLookTable.h.in "${CMAKE_CURRENT_BINARY_DIR}/vtkRAOrganLookTable.h" @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
  "${CMAKE_CURRENT_SOURCE_DIR}/../../Resources/organ-looks.json")

vtk_module_add_module(RapidAnatomy::RenderingRealistic
  CLASSES vtkRAOrganTextureSource vtkRASurfaceTexturing vtkRARealisticScene vtkRAShadowMapPass
  vtkRAShadowMapBakerPass
  SOURCES RASurfaceCharts.cxx RAOrganLooks.cxx
  HEADERS RAOrganLooks.h
  PRIVATE_HEADERS RASurfaceCharts.h)
vtk_module_link(RapidAnatomy::RenderingRealistic PRIVATE nlohmann_json::nlohmann_json)

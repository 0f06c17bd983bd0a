# The organ presets are compiled in: the library needs no resource file at run time.
file(READ "${CMAKE_CURRENT_SOURCE_DIR}/../../Resources/organ-presets.json" RA_ORGAN_PRESETS_JSON)
configure_file(vtkRAOrganPresetTable.h.in "${CMAKE_CURRENT_BINARY_DIR}/vtkRAOrganPresetTable.h" @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
  "${CMAKE_CURRENT_SOURCE_DIR}/../../Resources/organ-presets.json")

vtk_module_add_module(RapidAnatomy::FiltersSegmentation
  CLASSES vtkRAOrganPreset vtkRAOrganSegmentation vtkRAMixtureOfGaussiansSegmentation
    vtkRAPropagationLearningSegmentation
    vtkRAFlippingFreeDeformationSegmentation vtkRAContoursToLabelMap
  SOURCES RAVolume.cxx RAIntensityMixture.cxx RASeedCheck.cxx RASliceRaster.cxx
  PRIVATE_HEADERS RAVolume.h RAIntensityMixture.h RASeedCheck.h RASliceRaster.h)
# ITK, OpenCV and Eigen stay behind the .cxx files.
vtk_module_include(RapidAnatomy::FiltersSegmentation PRIVATE ${ITK_INCLUDE_DIRS})
vtk_module_link(RapidAnatomy::FiltersSegmentation PRIVATE ${ITK_LIBRARIES} ${OpenCV_LIBS}
  Eigen3::Eigen nlohmann_json::nlohmann_json)

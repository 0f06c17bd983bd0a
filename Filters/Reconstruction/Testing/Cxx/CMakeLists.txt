rapidanatomy_add_gtest(TestFiltersReconstruction
  SOURCES TestLabelMapToContours.cxx TestPlanarContoursToSurface.cxx
  LIBRARIES RapidAnatomy::FiltersReconstruction RapidAnatomy::FiltersMeshProcessing
    VTK::CommonDataModel VTK::CommonMath VTK::FiltersGeneral)
rapidanatomy_add_gtest(TestFiltersReconstructionData NEEDS_DATA
  SOURCES TestLabelMapToContoursData.cxx TestPlanarContoursToSurfaceData.cxx
  LIBRARIES RapidAnatomy::FiltersReconstruction RapidAnatomy::FiltersIO
    RapidAnatomy::FiltersMeshProcessing VTK::CommonDataModel VTK::CommonTransforms
    VTK::FiltersGeneral VTK::FiltersCore VTK::ImagingCore VTK::ImagingStencil
    VTK::CommonExecutionModel)

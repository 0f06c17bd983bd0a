rapidanatomy_add_gtest(TestFiltersReconstruction
  SOURCES TestLabelMapToContours.cxx
  LIBRARIES RapidAnatomy::FiltersReconstruction VTK::CommonDataModel)
rapidanatomy_add_gtest(TestFiltersReconstructionData NEEDS_DATA
  SOURCES TestLabelMapToContoursData.cxx
  LIBRARIES RapidAnatomy::FiltersReconstruction RapidAnatomy::FiltersIO VTK::CommonDataModel)

rapidanatomy_add_gtest(TestFiltersSegmentationData NEEDS_DATA
  SOURCES TestSegmentationData.cxx
  LIBRARIES RapidAnatomy::FiltersSegmentation RapidAnatomy::FiltersIO VTK::CommonDataModel
    VTK::CommonSystem)

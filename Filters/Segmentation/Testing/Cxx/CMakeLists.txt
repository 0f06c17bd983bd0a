rapidanatomy_add_gtest(TestFiltersSegmentationData NEEDS_DATA
  SOURCES TestSegmentationData.cxx
  LIBRARIES RapidAnatomy::FiltersSegmentation RapidAnatomy::FiltersIO
    RapidAnatomy::FiltersMeshProcessing VTK::CommonDataModel
    VTK::CommonSystem)
rapidanatomy_add_gtest(TestFiltersSegmentation
  SOURCES TestSegmentation.cxx
  LIBRARIES RapidAnatomy::FiltersSegmentation RapidAnatomy::FiltersPhantom
    RapidAnatomy::FiltersMeshProcessing VTK::CommonDataModel VTK::ImagingCore)

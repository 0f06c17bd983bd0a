rapidanatomy_add_gtest(TestFiltersSegmentationData NEEDS_DATA
  SOURCES TestSegmentationData.cxx
  LIBRARIES RapidAnatomy::FiltersSegmentation RapidAnatomy::FiltersIO
    RapidAnatomy::FiltersMeshProcessing VTK::CommonDataModel
    VTK::CommonSystem)
rapidanatomy_add_gtest(TestFiltersSegmentation
  SOURCES TestSegmentation.cxx TestPartialVolume.cxx TestCoarseGrid.cxx
    TestMaskSmoothing.cxx
  LIBRARIES RapidAnatomy::FiltersSegmentation RapidAnatomy::FiltersPhantom
    RapidAnatomy::FiltersMeshProcessing VTK::CommonDataModel VTK::ImagingCore)
# The partial-volume rule and the coarse grid are tested on the module's private kernel directly.
target_include_directories(TestFiltersSegmentation PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/../..")

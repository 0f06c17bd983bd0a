rapidanatomy_add_gtest(TestFiltersIO
  SOURCES TestMeshWriter.cxx TestMedicalImageWriter.cxx
  LIBRARIES RapidAnatomy::FiltersIO VTK::CommonDataModel VTK::IOXML)
rapidanatomy_add_gtest(TestFiltersIOData NEEDS_DATA
  SOURCES TestMedicalImageReader.cxx TestRTStructReader.cxx
  LIBRARIES RapidAnatomy::FiltersIO VTK::CommonDataModel gdcmMSFF)

rapidanatomy_add_gtest(TestFiltersPhantom
  SOURCES TestAbdominalPhantomSource.cxx
  LIBRARIES RapidAnatomy::FiltersPhantom RapidAnatomy::FiltersReconstruction VTK::CommonDataModel)

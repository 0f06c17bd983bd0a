rapidanatomy_add_gtest(TestFiltersMeshProcessing
  SOURCES TestQuadricSimplification.cxx
  LIBRARIES RapidAnatomy::FiltersMeshProcessing VTK::CommonDataModel VTK::FiltersCore
    VTK::FiltersSources)

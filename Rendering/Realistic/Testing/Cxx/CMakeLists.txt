rapidanatomy_add_gtest(TestRenderingRealistic
  SOURCES TestRealistic.cxx
  LIBRARIES RapidAnatomy::RenderingRealistic RapidAnatomy::FiltersIO VTK::FiltersSources
    VTK::CommonDataModel TinyGLTF::TinyGLTF)

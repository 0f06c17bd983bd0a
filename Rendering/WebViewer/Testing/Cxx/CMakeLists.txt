rapidanatomy_add_gtest(TestRenderingWebViewer
  SOURCES TestScenePageWriter.cxx
  LIBRARIES RapidAnatomy::RenderingWebViewer VTK::CommonCore)

rapidanatomy_add_gtest(TestRenderingRealistic
  SOURCES TestRealistic.cxx
  LIBRARIES RapidAnatomy::RenderingRealistic RapidAnatomy::FiltersIO VTK::FiltersSources
    VTK::CommonDataModel TinyGLTF::TinyGLTF)
# Rendering tests draw with OpenGL: under xvfb-run (Debian's VTK renders through X only). Each
# test starts its search for a free display at its own number (-n): xvfb-run -a alone lets tests
# that ctest -j starts together pick the same display, and one of them then fails to connect.
# -noreset: a test closes each window's display connection, and an X server resets when its last
# client leaves; a window opened during the reset fails to connect ("bad X server connection").
find_program(RA_XVFB_RUN xvfb-run)
add_executable(TestRenderingRealisticImages TestRealisticRendering.cxx)
target_link_libraries(TestRenderingRealisticImages PRIVATE RapidAnatomy::RenderingRealistic
  VTK::FiltersSources VTK::FiltersCore VTK::RenderingCore VTK::RenderingOpenGL2 VTK::CommonDataModel
  VTK::IOImage
  RapidAnatomyTestSupport)
if (RA_XVFB_RUN)
  add_test(NAME TestRenderingRealisticImages.ShadingModes
    COMMAND ${RA_XVFB_RUN} -a -n 130 -s "-screen 0 1024x768x24 -noreset" $<TARGET_FILE:TestRenderingRealisticImages>)
  set_tests_properties(TestRenderingRealisticImages.ShadingModes PROPERTIES LABELS unit)
endif ()

add_executable(TestRenderingRealisticBaselines TestRealisticBaselines.cxx)
target_link_libraries(TestRenderingRealisticBaselines PRIVATE RapidAnatomy::RenderingRealistic
  RapidAnatomy::FiltersPhantom RapidAnatomy::FiltersReconstruction
  RapidAnatomy::FiltersMeshProcessing VTK::ImagingCore VTK::IOImage
  VTK::RenderingCore VTK::RenderingOpenGL2 VTK::CommonDataModel RapidAnatomyTestSupport)
target_compile_definitions(TestRenderingRealisticBaselines PRIVATE
  RA_BASELINE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../Data/Baseline")
if (RA_XVFB_RUN)
  add_test(NAME TestRenderingRealisticBaselines.Images
    COMMAND ${RA_XVFB_RUN} -a -n 140 -s "-screen 0 1024x768x24 -noreset" $<TARGET_FILE:TestRenderingRealisticBaselines>)
  set_tests_properties(TestRenderingRealisticBaselines.Images PROPERTIES LABELS unit)
endif ()

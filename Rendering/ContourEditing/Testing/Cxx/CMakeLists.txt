# The editor renders into an X window: under xvfb-run (Debian's VTK has no off-screen-only
# backend). The test is skipped, not failed, where xvfb-run is missing.
find_program(RA_XVFB_RUN xvfb-run)
add_executable(TestRenderingContourEditing TestContourEditor.cxx)
target_link_libraries(TestRenderingContourEditing PRIVATE RapidAnatomy::RenderingContourEditing
  RapidAnatomy::FiltersPhantom RapidAnatomy::FiltersSegmentation VTK::InteractionStyle
  VTK::InteractionWidgets VTK::RenderingOpenGL2 VTK::RenderingCore RapidAnatomyTestSupport)
if (RA_XVFB_RUN)
  add_test(NAME TestRenderingContourEditing.PlaybackEdit
    COMMAND ${RA_XVFB_RUN} -a -n 150 -s "-screen 0 1024x768x24 -noreset" $<TARGET_FILE:TestRenderingContourEditing>)
  set_tests_properties(TestRenderingContourEditing.PlaybackEdit PROPERTIES LABELS unit)
endif ()

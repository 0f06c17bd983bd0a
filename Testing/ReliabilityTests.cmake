# Seeds anywhere inside the organ: the liver of the shared 20-slice DICOM series from one point on
# its first, middle and last slice must come out the same. Included from Testing/CMakeLists.txt
# once ra_python is known.
if (RAPIDANATOMY_HAVE_DATA)
  add_test(NAME CLI.SeedOnFirstMiddleAndLastSlice
    COMMAND "${ra_python}" "${CMAKE_CURRENT_SOURCE_DIR}/check-seeds.py" "$<TARGET_FILE:rapid-anatomy>"
      "${data}/totalseg-abdomen-dicom/series" -93.3 -164.1 "${work}/seeds")
  set_tests_properties(CLI.SeedOnFirstMiddleAndLastSlice PROPERTIES LABELS "cli;data"
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/${RAPIDANATOMY_PYTHON_DESTINATION}")
endif ()

# Fuzz targets. With RAPIDANATOMY_FUZZ (clang; `make fuzz`), libFuzzer binaries over modules built
# with -fsanitize=fuzzer-no-link; otherwise each target with FuzzDriver.cxx, run by CTest over the
# inputs that fuzzing found (Testing/Fuzz/regressions/TARGET/) so that every find stays fixed.
set(rapidanatomy_fuzz_targets ImageReader DicomSeries RTStruct LabelMapToContours ContoursToSurface)
foreach (target IN LISTS rapidanatomy_fuzz_targets)
  if (RAPIDANATOMY_FUZZ)
    add_executable(fuzz-${target} Fuzz${target}.cxx)
    target_link_options(fuzz-${target} PRIVATE -fsanitize=fuzzer)
  else ()
    add_executable(fuzz-${target} Fuzz${target}.cxx FuzzDriver.cxx)
  endif ()
  target_link_libraries(fuzz-${target} PRIVATE
    RapidAnatomy::FiltersIO RapidAnatomy::FiltersReconstruction VTK::CommonCore VTK::CommonDataModel)
  file(GLOB regressions "${CMAKE_CURRENT_SOURCE_DIR}/regressions/${target}/*")
  if (BUILD_TESTING AND regressions AND NOT RAPIDANATOMY_FUZZ)
    add_test(NAME Fuzz.${target}.Regressions COMMAND fuzz-${target} ${regressions})
    set_tests_properties(Fuzz.${target}.Regressions PROPERTIES LABELS unit)
  endif ()
endforeach ()
add_custom_target(fuzz-targets)
foreach (target IN LISTS rapidanatomy_fuzz_targets)
  add_dependencies(fuzz-targets fuzz-${target})
endforeach ()

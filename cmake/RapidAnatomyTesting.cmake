# Test helpers shared by every module's Testing/Cxx folder. One style: GoogleTest executables,
# one per module, registered test by test with gtest_discover_tests.
include(GoogleTest)

add_library(RapidAnatomyTestSupport INTERFACE)
target_include_directories(RapidAnatomyTestSupport INTERFACE "${CMAKE_SOURCE_DIR}/Testing")
target_compile_definitions(RapidAnatomyTestSupport INTERFACE
  RA_TEST_DATA_DIR="${RAPIDANATOMY_DATA_DIR}"
  RA_TEST_OUTPUT_DIR="${CMAKE_BINARY_DIR}/Testing/Temporary")
target_link_libraries(RapidAnatomyTestSupport INTERFACE GTest::gtest GTest::gtest_main)
file(MAKE_DIRECTORY "${CMAKE_BINARY_DIR}/Testing/Temporary")

# rapidanatomy_add_gtest(<name> SOURCES ... LIBRARIES ... [NEEDS_DATA])
# NEEDS_DATA tests are registered only when ../shared/data is present.
function (rapidanatomy_add_gtest name)
  cmake_parse_arguments(arg "NEEDS_DATA" "" "SOURCES;LIBRARIES" ${ARGN})
  if (arg_NEEDS_DATA AND NOT RAPIDANATOMY_HAVE_DATA)
    return ()
  endif ()
  add_executable(${name} ${arg_SOURCES})
  target_link_libraries(${name} PRIVATE ${arg_LIBRARIES} RapidAnatomyTestSupport)
  gtest_discover_tests(${name}
    TEST_PREFIX "${name}."
    DISCOVERY_TIMEOUT 60
    PROPERTIES LABELS "$<IF:$<BOOL:${arg_NEEDS_DATA}>,data,unit>")
endfunction ()

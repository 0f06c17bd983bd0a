# Benchmark programs: they print figures for our filters and, in the same run, for the peers.
# They are built with the project but are not tests (no timing is asserted anywhere).
add_executable(ra-benchmark-reconstruction BenchmarkReconstruction.cxx)
target_link_libraries(ra-benchmark-reconstruction PRIVATE
  RapidAnatomy::FiltersIO RapidAnatomy::FiltersPhantom RapidAnatomy::FiltersReconstruction
  RapidAnatomy::FiltersMeshProcessing
  VTK::FiltersCore VTK::FiltersGeneral VTK::FiltersModeling VTK::CommonDataModel)
target_compile_definitions(ra-benchmark-reconstruction PRIVATE
  RA_DATA_DIR="${RAPIDANATOMY_DATA_DIR}")

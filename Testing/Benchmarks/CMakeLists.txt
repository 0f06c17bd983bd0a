# Benchmark programs: they print figures for our filters and, in the same run, for the peers.
# They are built with the project but are not tests (no timing is asserted anywhere).
# The tests' helpers serve the benchmarks too, so that test and benchmark measure alike: the
# label-map padding of the peer recipe (RALabelBorder.h), the fidelity measure (Dice and distance
# against a label, RASurfaceFidelity.h).
include_directories("${PROJECT_SOURCE_DIR}/Testing")
add_executable(ra-benchmark-reconstruction BenchmarkReconstruction.cxx)
target_link_libraries(ra-benchmark-reconstruction PRIVATE
  RapidAnatomy::FiltersIO RapidAnatomy::FiltersPhantom RapidAnatomy::FiltersReconstruction
  RapidAnatomy::FiltersMeshProcessing
  VTK::FiltersCore VTK::FiltersGeneral VTK::FiltersModeling VTK::ImagingCore VTK::CommonDataModel)
target_compile_definitions(ra-benchmark-reconstruction PRIVATE
  RA_DATA_DIR="${RAPIDANATOMY_DATA_DIR}")

find_package(meshoptimizer QUIET)
# CGAL's Garland-Heckbert policies solve their quadrics with Eigen.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
add_executable(ra-benchmark-mesh-processing BenchmarkMeshProcessing.cxx)
target_link_libraries(ra-benchmark-mesh-processing PRIVATE
  RapidAnatomy::FiltersIO RapidAnatomy::FiltersReconstruction RapidAnatomy::FiltersMeshProcessing
  VTK::FiltersCore VTK::CommonDataModel CGAL::CGAL Eigen3::Eigen)
target_compile_definitions(ra-benchmark-mesh-processing PRIVATE CGAL_EIGEN3_ENABLED)
if (TARGET meshoptimizer::meshoptimizer)
  target_link_libraries(ra-benchmark-mesh-processing PRIVATE meshoptimizer::meshoptimizer)
else ()
  target_link_libraries(ra-benchmark-mesh-processing PRIVATE meshoptimizer)
endif ()
target_compile_definitions(ra-benchmark-mesh-processing PRIVATE
  RA_DATA_DIR="${RAPIDANATOMY_DATA_DIR}")

add_executable(ra-benchmark-segmentation BenchmarkSegmentation.cxx)
target_link_libraries(ra-benchmark-segmentation PRIVATE
  RapidAnatomy::FiltersIO RapidAnatomy::FiltersSegmentation RapidAnatomy::FiltersPhantom
  VTK::ImagingCore VTK::ImagingMorphological VTK::CommonDataModel)
# The segmentation tests' Dice and label helpers, so that test and benchmark measure alike.
target_include_directories(ra-benchmark-segmentation PRIVATE
  "${PROJECT_SOURCE_DIR}/Filters/Segmentation/Testing/Cxx")
target_compile_definitions(ra-benchmark-segmentation PRIVATE
  RA_DATA_DIR="${RAPIDANATOMY_DATA_DIR}")

add_executable(ra-benchmark-rendering BenchmarkRendering.cxx)
target_link_libraries(ra-benchmark-rendering PRIVATE
  RapidAnatomy::RenderingRealistic VTK::FiltersCore VTK::IOXML VTK::RenderingCore
  VTK::RenderingOpenGL2 VTK::CommonDataModel)

# Benchmarks that run the command-line tool in a child process (build, scene) and read its
# reports, beside the Slicer recipe in the same run.
foreach (kind IN ITEMS Build Scene)
  string(TOLOWER "${kind}" name)
  add_executable(ra-benchmark-${name} Benchmark${kind}.cxx)
  target_link_libraries(ra-benchmark-${name} PRIVATE
    RapidAnatomy::FiltersIO RapidAnatomy::FiltersPhantom RapidAnatomy::FiltersMeshProcessing
    VTK::FiltersCore VTK::FiltersGeneral VTK::ImagingCore VTK::CommonDataModel
    nlohmann_json::nlohmann_json)
  target_compile_definitions(ra-benchmark-${name} PRIVATE
    RA_DATA_DIR="${RAPIDANATOMY_DATA_DIR}" RA_TOOL="$<TARGET_FILE:rapid-anatomy>")
  add_dependencies(ra-benchmark-${name} rapid-anatomy)
endforeach ()

add_executable(ra-benchmark-smoothness BenchmarkSmoothness.cxx)
target_link_libraries(ra-benchmark-smoothness PRIVATE
  RapidAnatomy::FiltersCore RapidAnatomy::FiltersIO RapidAnatomy::FiltersPhantom
  RapidAnatomy::FiltersMeshProcessing RapidAnatomy::FiltersSegmentation
  VTK::FiltersCore VTK::FiltersGeneral VTK::FiltersHybrid VTK::ImagingCore VTK::ImagingStencil
  VTK::IOXML
  VTK::CommonDataModel VTK::CommonTransforms
  nlohmann_json::nlohmann_json)
target_compile_definitions(ra-benchmark-smoothness PRIVATE
  RA_DATA_DIR="${RAPIDANATOMY_DATA_DIR}" RA_TOOL="$<TARGET_FILE:rapid-anatomy>"
  RA_TEST_DATA_DIR="${RAPIDANATOMY_DATA_DIR}" RA_TEST_OUTPUT_DIR="${CMAKE_BINARY_DIR}/Testing/Temporary")
add_dependencies(ra-benchmark-smoothness rapid-anatomy)

rapidanatomy_add_gtest(TestFiltersMeshProcessing
  SOURCES TestQuadricSimplification.cxx TestVirtualGeometry.cxx TestAdvancingFrontRemeshing.cxx
    TestEditableMesh.cxx TestSurfaceFairing.cxx TestOrganContacts.cxx TestMeshQuality.cxx
    TestParallel.cxx TestLabelBorder.cxx
  LIBRARIES RapidAnatomy::FiltersMeshProcessing RapidAnatomy::FiltersCore VTK::CommonDataModel
    VTK::CommonTransforms
    VTK::FiltersCore VTK::FiltersGeneral VTK::FiltersModeling VTK::FiltersSources VTK::ImagingCore)
# The unit tests also exercise the module's private kernel (virtual geometry, mesh import), and
# the label-map padding the benchmarks' peer shares with the data tests.
target_include_directories(TestFiltersMeshProcessing PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/../.."
  "${PROJECT_SOURCE_DIR}/Testing")
rapidanatomy_add_gtest(TestFiltersMeshProcessingData NEEDS_DATA
  SOURCES TestMeshProcessingData.cxx
  LIBRARIES RapidAnatomy::FiltersMeshProcessing RapidAnatomy::FiltersReconstruction
    RapidAnatomy::FiltersIO VTK::CommonDataModel VTK::CommonTransforms VTK::FiltersCore
    VTK::FiltersGeneral VTK::FiltersSources VTK::ImagingCore VTK::ImagingStencil)

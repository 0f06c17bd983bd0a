vtk_module_add_module(RapidAnatomy::FiltersMeshProcessing
  CLASSES vtkRAMeshQuality vtkRAQuadricSimplification vtkRAAdvancingFrontRemeshing
    vtkRAOrganContacts vtkRASurfaceFairing
  SOURCES RAIndexedMesh.cxx RAVirtualGeometry.cxx RAEditableMesh.cxx RAEditableMeshRegions.cxx
    RAAdvancingFront.cxx RARemeshing.cxx RARemeshPart.cxx RAQuadricSimplifier.cxx
    RAMeshImprovement.cxx RAMeshImprover.cxx RAMeshRefinement.cxx RAMeshRepair.cxx
    RAMeshSearch.cxx RAMeshOffSurface.cxx RATriangleIntersection.cxx RASelfIntersections.cxx
    RASizingField.cxx RAOrganContacts.cxx RASignedDistance.cxx RASurfaceFairing.cxx
  HEADERS RASelfIntersections.h
  PRIVATE_HEADERS RAIndexedMesh.h RAMeshGeometry.h RAVirtualGeometry.h RAEditableMesh.h
    RAAdvancingFront.h RAMeshImprovement.h RAMeshImprover.h RARemeshing.h RARemeshPart.h
    RAQuadricSimplifier.h RASizingField.h RAOrganContacts.h RAMeshTopology.h RASurfaceFairing.h)
# CGAL (self-intersection test) stays inside the .cxx file. With TBB (VTK's SMP backend here),
# CGAL's self-intersection test runs on every core.
vtk_module_link(RapidAnatomy::FiltersMeshProcessing PRIVATE CGAL::CGAL)
find_package(TBB QUIET)
if (TBB_FOUND)
  vtk_module_link(RapidAnatomy::FiltersMeshProcessing PRIVATE TBB::tbb)
  vtk_module_definitions(RapidAnatomy::FiltersMeshProcessing PRIVATE CGAL_LINKED_WITH_TBB)
endif ()

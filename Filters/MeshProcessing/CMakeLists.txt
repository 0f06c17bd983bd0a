vtk_module_add_module(RapidAnatomy::FiltersMeshProcessing
  CLASSES vtkRAMeshQuality vtkRAQuadricSimplification vtkRAAdvancingFrontRemeshing
  SOURCES RAIndexedMesh.cxx RAVirtualGeometry.cxx RAEditableMesh.cxx RAAdvancingFront.cxx
    RAMeshImprovement.cxx RATriangleIntersection.cxx RASelfIntersections.cxx RASizingField.cxx
  HEADERS RASelfIntersections.h
  PRIVATE_HEADERS RAIndexedMesh.h RAMeshGeometry.h RAVirtualGeometry.h RAEditableMesh.h
    RAAdvancingFront.h RAMeshImprovement.h RASizingField.h)
# CGAL (self-intersection test) stays inside the .cxx file.
vtk_module_link(RapidAnatomy::FiltersMeshProcessing PRIVATE CGAL::CGAL)

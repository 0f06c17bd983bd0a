vtk_module_add_module(RapidAnatomy::FiltersMeshProcessing
  CLASSES vtkRAMeshQuality vtkRAQuadricSimplification
  SOURCES RAIndexedMesh.cxx RAVirtualGeometry.cxx
  PRIVATE_HEADERS RAIndexedMesh.h RAMeshGeometry.h RAVirtualGeometry.h)
# CGAL (self-intersection test) stays inside the .cxx file.
vtk_module_link(RapidAnatomy::FiltersMeshProcessing PRIVATE CGAL::CGAL)

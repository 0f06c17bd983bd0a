set(classes
  vtkRALabelMapToContours
  vtkRALabelMapIslands
  vtkRAPlanarContoursToSurface)

vtk_module_add_module(RapidAnatomy::FiltersReconstruction
  CLASSES ${classes}
  NOWRAP_CLASSES vtkRAMarchingSquares vtkRAContourStack vtkRASlicePairTriangulator
  SOURCES RAContourRepair.cxx vtkRASlicePairContacts.cxx
  PRIVATE_HEADERS RAContourRepair.h RAPlanarGeometry.h)
# CGAL (2-D constrained Delaunay, exact predicates) and GEOS (contour repair) stay inside the
# .cxx files.
vtk_module_link(RapidAnatomy::FiltersReconstruction PRIVATE CGAL::CGAL GEOS::geos_c)

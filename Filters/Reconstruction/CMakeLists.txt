set(classes
  vtkRALabelMapToContours
  vtkRALabelMapIslands
  vtkRAPlanarContoursToSurface)

vtk_module_add_module(RapidAnatomy::FiltersReconstruction
  CLASSES ${classes}
  NOWRAP_CLASSES vtkRAMarchingSquares vtkRAContourStack vtkRASlicePairTriangulator)
# CGAL (2-D constrained Delaunay, exact predicates) stays inside the .cxx files.
vtk_module_link(RapidAnatomy::FiltersReconstruction PRIVATE CGAL::CGAL)

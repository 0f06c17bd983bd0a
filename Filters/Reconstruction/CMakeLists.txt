set(classes
  vtkRALabelMapToContours)

vtk_module_add_module(RapidAnatomy::FiltersReconstruction
  CLASSES ${classes}
  NOWRAP_CLASSES vtkRAMarchingSquares)

vtk_module_add_module(RapidAnatomy::FiltersCore
  HEADER_ONLY
  HEADERS vtkRAContourSchema.h vtkRAParallel.h)

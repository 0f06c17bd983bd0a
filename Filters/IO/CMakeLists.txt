set(classes
  vtkRAMedicalImageReader
  vtkRAMedicalImageWriter
  vtkRAMeshWriter
  vtkRARTStructReader
  vtkRAModelExporter)

vtk_module_add_module(RapidAnatomy::FiltersIO
  CLASSES ${classes}
  NOWRAP_CLASSES vtkRAAtomicFile
  SOURCES RADicomScreen.cxx
  PRIVATE_HEADERS vtkRADicomText.h RADicomScreen.h)
# ITK and GDCM stay behind the .cxx files: no public header names them. (ITK_USE_FILE is not
# used because it would put ITK on every target's include path.)
vtk_module_include(RapidAnatomy::FiltersIO PRIVATE ${ITK_INCLUDE_DIRS})
vtk_module_link(RapidAnatomy::FiltersIO PRIVATE ${ITK_LIBRARIES} gdcmMSFF gdcmDSED gdcmCommon ZLIB::ZLIB
  TinyGLTF::TinyGLTF)

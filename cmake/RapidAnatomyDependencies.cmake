# The third-party libraries the filter modules link PRIVATE (none of their types reach a public
# header). Included by the top-level project, after VTK, and by the ParaView plugin's project
# (Modules/ParaView), after ParaView, which brings its own VTK: the same module files build
# against either.
find_package(ITK 5.2 REQUIRED COMPONENTS
  ITKCommon ITKIOImageBase ITKIOGDCM ITKIONIFTI ITKIONRRD ITKIOMeta ITKSmoothing ITKDistanceMap)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc ml)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(TinyGLTF REQUIRED)
find_package(GDCM REQUIRED)
find_package(ZLIB REQUIRED)
find_package(CGAL 5.5 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(GEOS 3.10 REQUIRED CONFIG)

// 3D Slicer's label-map-to-model recipe rebuilt from VTK, the peer of the benchmarks: the label
// map padded by a voxel where the label reaches its border (so the surface is closed, as
// Slicer's closed-surface conversion makes it), discrete flying edges on one label, then
// windowed sinc smoothing (20 iterations, pass band 0.01, as Slicer's segmentation export), as
// triangles.
#ifndef RASlicerRecipe_h
#define RASlicerRecipe_h

#include "RALabelBorder.h"

#include "vtkDiscreteFlyingEdges3D.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkTriangleFilter.h"
#include "vtkWindowedSincPolyDataFilter.h"

namespace rabench
{
inline vtkSmartPointer<vtkPolyData> SlicerRecipe(vtkImageData* labels, int label)
{
  vtkNew<vtkDiscreteFlyingEdges3D> iso;
  iso->SetInputData(ratest::ClosedAtTheBorder(labels, label));
  iso->SetValue(0, label);
  iso->ComputeNormalsOff();
  iso->ComputeGradientsOff();
  vtkNew<vtkWindowedSincPolyDataFilter> smooth;
  smooth->SetInputConnection(iso->GetOutputPort());
  smooth->SetNumberOfIterations(20);
  smooth->SetPassBand(0.01);
  smooth->BoundarySmoothingOff();
  smooth->FeatureEdgeSmoothingOff();
  smooth->NonManifoldSmoothingOn();
  smooth->NormalizeCoordinatesOn();
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputConnection(smooth->GetOutputPort());
  triangles->Update();
  return triangles->GetOutput();
}
}

#endif

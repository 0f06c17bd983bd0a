// How well a closed surface matches the label map it was built from: Dice of its voxelisation and
// mean symmetric distance to the label's voxel surface. Shared by the reconstruction and mesh
// processing data tests.
#ifndef RASurfaceFidelity_h
#define RASurfaceFidelity_h

#include "RALabelBorder.h"
#include "RATestSupport.h"

#include "vtkRAMeshQuality.h"

#include "vtkDiscreteFlyingEdges3D.h"
#include "vtkImageStencilToImage.h"
#include "vtkMatrix3x3.h"
#include "vtkPointData.h"
#include "vtkPolyDataToImageStencil.h"
#include "vtkTransform.h"
#include "vtkTransformPolyDataFilter.h"

namespace ratest
{
/// The surface in the image's axis-aligned frame (index * spacing + origin), where VTK's
/// stencil and contour filters work.
inline vtkSmartPointer<vtkPolyData> ToImageFrame(vtkPolyData* surface, vtkImageData* image)
{
  vtkNew<vtkTransform> t;
  const double* o = image->GetOrigin();
  double m[16] = { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1 };
  const double* d = image->GetDirectionMatrix()->GetData();
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      m[4 * r + c] = d[3 * c + r]; // transpose: physical -> index axes
    }
  }
  t->Translate(o);
  t->Concatenate(m);
  t->Translate(-o[0], -o[1], -o[2]);
  vtkNew<vtkTransformPolyDataFilter> f;
  f->SetInputData(surface);
  f->SetTransform(t);
  f->Update();
  return f->GetOutput();
}

struct Fidelity
{
  double Dice, MeanDistance;
};

/// Dice of the voxelised surface against the label, and mean symmetric distance (mm) to the
/// label's voxel-boundary surface (discrete flying edges, no smoothing, closed at the border).
inline Fidelity Compare(vtkPolyData* surface, vtkImageData* labels, int label)
{
  vtkSmartPointer<vtkPolyData> local = ToImageFrame(surface, labels);
  vtkNew<vtkPolyDataToImageStencil> stencil;
  stencil->SetInputData(local);
  stencil->SetOutputOrigin(labels->GetOrigin());
  stencil->SetOutputSpacing(labels->GetSpacing());
  stencil->SetOutputWholeExtent(labels->GetExtent());
  vtkNew<vtkImageStencilToImage> mask;
  mask->SetInputConnection(stencil->GetOutputPort());
  mask->SetInsideValue(1);
  mask->SetOutsideValue(0);
  mask->SetOutputScalarTypeToUnsignedChar();
  mask->Update();
  auto* ours = static_cast<unsigned char*>(mask->GetOutput()->GetScalarPointer());
  vtkDataArray* ref = labels->GetPointData()->GetScalars();
  size_t both = 0, a = 0, b = 0;
  for (vtkIdType v = 0; v < ref->GetNumberOfTuples(); ++v)
  {
    const bool inRef = ref->GetComponent(v, 0) == label, inOurs = ours[v] != 0;
    both += inRef && inOurs;
    a += inOurs;
    b += inRef;
  }
  // Reference: the label's voxel surface, closed where the label leaves the field of view as
  // the model is. Flying edges maps through the direction matrix, so it is in patient space
  // like the reconstruction.
  vtkNew<vtkDiscreteFlyingEdges3D> iso;
  iso->SetInputData(ClosedAtTheBorder(labels, label));
  iso->SetValue(0, label);
  vtkNew<vtkRAMeshQuality> quality;
  quality->SetInputData(surface);
  quality->SetInputConnection(1, iso->GetOutputPort());
  quality->ComputeSelfIntersectionsOff();
  quality->Update();
  const double d = quality->GetMeanDistance();
  return { ratest::Dice(both, a, b), d };
}
}

#endif

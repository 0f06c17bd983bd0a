// A label map closed round a label that reaches its border, as 3D Slicer pads a segment's
// labelmap before it makes the closed surface: the peer recipe and the fidelity reference then
// close an organ where it leaves the field of view, as our models do.
#ifndef RALabelBorder_h
#define RALabelBorder_h

#include "vtkDataArray.h"
#include "vtkImageConstantPad.h"
#include "vtkImageData.h"
#include "vtkMatrix3x3.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"

namespace ratest
{
/// Whether a voxel of \a label lies on a face of the label map's extent.
inline bool LabelTouchesBorder(vtkImageData* labels, int label)
{
  int e[6];
  labels->GetExtent(e);
  vtkDataArray* scalars = labels->GetPointData()->GetScalars();
  auto at = [&](int i, int j, int k)
  {
    const vtkIdType nx = e[1] - e[0] + 1, ny = e[3] - e[2] + 1;
    const vtkIdType id = (k - e[4]) * nx * ny + (j - e[2]) * nx + (i - e[0]);
    return scalars->GetComponent(id, 0) == label;
  };
  for (int k = e[4]; k <= e[5]; ++k)
  {
    for (int j = e[2]; j <= e[3]; ++j)
    {
      if (k == e[4] || k == e[5] || j == e[2] || j == e[3])
      {
        for (int i = e[0]; i <= e[1]; ++i)
        {
          if (at(i, j, k))
          {
            return true;
          }
        }
      }
      else if (at(e[0], j, k) || at(e[1], j, k)) // an inner row: its two ends
      {
        return true;
      }
    }
  }
  return false;
}

/// \a labels with one voxel of background (0) round it where \a label reaches its border
/// (Slicer's IsLabelmapPaddingNecessary and PadLabelmap); \a labels itself where it does not.
inline vtkSmartPointer<vtkImageData> ClosedAtTheBorder(vtkImageData* labels, int label)
{
  if (!LabelTouchesBorder(labels, label))
  {
    return labels;
  }
  int e[6];
  labels->GetExtent(e);
  vtkNew<vtkImageConstantPad> pad;
  pad->SetInputData(labels);
  pad->SetConstant(0);
  pad->SetOutputWholeExtent(e[0] - 1, e[1] + 1, e[2] - 1, e[3] + 1, e[4] - 1, e[5] + 1);
  pad->Update();
  auto padded = vtkSmartPointer<vtkImageData>::New();
  padded->ShallowCopy(pad->GetOutput());
  padded->SetDirectionMatrix(labels->GetDirectionMatrix());
  return padded;
}
}

#endif

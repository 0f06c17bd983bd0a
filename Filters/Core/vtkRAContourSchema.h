/**
 * \file vtkRAContourSchema.h
 * \brief The layout of a set of planar contours, as every reader, filter and editor that
 * makes or takes one has it.
 *
 * A contour set is a vtkPolyData of closed polylines (each cell's last point id repeats its
 * first), in patient millimetres (DICOM LPS), one cell per contour. Outer loops run
 * counter-clockwise seen along the slice normal, holes clockwise.
 *
 * Cell data:
 * - "SliceIndex" (int): the slice the contour lies on, in the order of the slices;
 * - "SlicePosition" (double): the slice's position along the normal, mm;
 * - "ROIName" (string, RT Structure Sets): the ROI the contour belongs to.
 *
 * Field data:
 * - "SliceNormal" (3 doubles): the normal of the slices (when missing, consumers estimate it
 *   from the contours' Newell normals);
 * - "Label" (int, from label maps and the editor): the label value of the organ;
 * - "ROIName" and "ROINumber" (RT Structure Sets).
 */
#ifndef vtkRAContourSchema_h
#define vtkRAContourSchema_h

#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <algorithm>
#include <vector>

namespace vtkRAContourSchema
{
constexpr const char* SliceIndex = "SliceIndex";
constexpr const char* SlicePosition = "SlicePosition";
constexpr const char* ROIName = "ROIName";
constexpr const char* SliceNormal = "SliceNormal";
constexpr const char* Label = "Label";
constexpr const char* ROINumber = "ROINumber";
/// mm: slice positions closer than this are one slice.
constexpr double SliceTolerance = 1e-3;

/// An empty "SliceIndex" cell array.
inline vtkSmartPointer<vtkIntArray> NewSliceIndexArray()
{
  auto a = vtkSmartPointer<vtkIntArray>::New();
  a->SetName(SliceIndex);
  return a;
}

/// An empty "SlicePosition" cell array.
inline vtkSmartPointer<vtkDoubleArray> NewSlicePositionArray()
{
  auto a = vtkSmartPointer<vtkDoubleArray>::New();
  a->SetName(SlicePosition);
  return a;
}

/// Adds the "SliceNormal" field array.
inline void AddSliceNormal(vtkFieldData* fields, const double normal[3])
{
  vtkNew<vtkDoubleArray> a;
  a->SetName(SliceNormal);
  a->SetNumberOfComponents(3);
  a->InsertNextTuple(normal);
  fields->AddArray(a);
}

/// The median gap between consecutive slices of \a contours (mm; 0 with fewer than two slices).
inline double MedianSliceGap(vtkPolyData* contours)
{
  vtkDataArray* positions = contours ? contours->GetCellData()->GetArray(SlicePosition) : nullptr;
  if (!positions)
  {
    return 0.0;
  }
  std::vector<double> z;
  for (vtkIdType c = 0; c < positions->GetNumberOfTuples(); ++c)
  {
    z.push_back(positions->GetComponent(c, 0));
  }
  std::sort(z.begin(), z.end());
  std::vector<double> gaps;
  for (size_t i = 1; i < z.size(); ++i)
  {
    // Contours of one slice share its position up to rounding.
    if (z[i] - z[i - 1] > SliceTolerance)
    {
      gaps.push_back(z[i] - z[i - 1]);
    }
  }
  if (gaps.empty())
  {
    return 0.0;
  }
  std::nth_element(gaps.begin(), gaps.begin() + gaps.size() / 2, gaps.end());
  return gaps[gaps.size() / 2];
}

/// Adds the "Label" field array.
inline void AddLabel(vtkFieldData* fields, int label)
{
  vtkNew<vtkIntArray> a;
  a->SetName(Label);
  a->InsertNextValue(label);
  fields->AddArray(a);
}
}

#endif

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

#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkSmartPointer.h"

namespace vtkRAContourSchema
{
constexpr const char* SliceIndex = "SliceIndex";
constexpr const char* SlicePosition = "SlicePosition";
constexpr const char* ROIName = "ROIName";
constexpr const char* SliceNormal = "SliceNormal";
constexpr const char* Label = "Label";
constexpr const char* ROINumber = "ROINumber";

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

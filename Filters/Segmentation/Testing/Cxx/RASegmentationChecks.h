// Helpers of the segmentation tests and benchmark: overlap with a reference mask, one label of a
// map as a mask, and seeds inside it.
#ifndef RASegmentationChecks_h
#define RASegmentationChecks_h

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"

#include <array>
#include <cmath>
#include <vector>

namespace ratest
{
/// Dice coefficient of the non-zero voxels of two label maps on the same grid.
inline double Dice(vtkImageData* a, vtkImageData* b)
{
  vtkDataArray* va = a->GetPointData()->GetScalars();
  vtkDataArray* vb = b->GetPointData()->GetScalars();
  if (!va || !vb || va->GetNumberOfTuples() != vb->GetNumberOfTuples())
  {
    return -1;
  }
  double both = 0, sa = 0, sb = 0;
  for (vtkIdType i = 0; i < va->GetNumberOfTuples(); ++i)
  {
    const bool ia = va->GetTuple1(i) != 0, ib = vb->GetTuple1(i) != 0;
    both += ia && ib;
    sa += ia;
    sb += ib;
  }
  return sa + sb > 0 ? 2 * both / (sa + sb) : 1.0;
}

/// Label \a label of \a labels as a 0/1 map.
inline vtkSmartPointer<vtkImageData> LabelOnly(vtkImageData* labels, int label)
{
  auto out = vtkSmartPointer<vtkImageData>::New();
  out->DeepCopy(labels);
  vtkDataArray* v = out->GetPointData()->GetScalars();
  for (vtkIdType i = 0; i < v->GetNumberOfTuples(); ++i)
  {
    v->SetTuple1(i, v->GetTuple1(i) == label ? 1 : 0);
  }
  return out;
}

/// Voxels of \a mask (non-zero) ordered along the mask's longest extent; \a fraction in [0, 1]
/// picks the one at that quantile among voxels at least \a depth voxels from the background
/// (6-neighbour steps), returned as an LPS point.
inline std::array<double, 3> SeedInside(vtkImageData* mask, double fraction, int depth = 2)
{
  int dims[3];
  mask->GetDimensions(dims);
  vtkDataArray* v = mask->GetPointData()->GetScalars();
  auto at = [&](int i, int j, int k)
  {
    if (i < 0 || j < 0 || k < 0 || i >= dims[0] || j >= dims[1] || k >= dims[2])
    {
      return false;
    }
    return v->GetTuple1(i + dims[0] * (j + static_cast<vtkIdType>(dims[1]) * k)) != 0;
  };
  std::vector<std::array<int, 3>> deep;
  double lo[3] = { 1e30, 1e30, 1e30 }, hi[3] = { -1e30, -1e30, -1e30 };
  for (int k = 0; k < dims[2]; ++k)
    for (int j = 0; j < dims[1]; ++j)
      for (int i = 0; i < dims[0]; ++i)
      {
        bool inside = true;
        for (int d = -depth; d <= depth && inside; ++d)
        {
          inside = at(i + d, j, k) && at(i, j + d, k) && at(i, j, k + d);
        }
        if (inside)
        {
          deep.push_back({ i, j, k });
          const int p[3] = { i, j, k };
          for (int a = 0; a < 3; ++a)
          {
            lo[a] = std::min(lo[a], double(p[a]));
            hi[a] = std::max(hi[a], double(p[a]));
          }
        }
      }
  if (deep.empty())
  {
    return { NAN, NAN, NAN };
  }
  double centre[3];
  for (int a = 0; a < 3; ++a)
  {
    centre[a] = 0;
    for (const auto& p : deep)
    {
      centre[a] += p[a];
    }
    centre[a] /= deep.size();
  }
  // Along the longest axis of the deep voxels' box, the quantile; across it, the voxel nearest
  // the centre line.
  int axis = 0;
  for (int a = 1; a < 3; ++a)
  {
    if (hi[a] - lo[a] > hi[axis] - lo[axis])
    {
      axis = a;
    }
  }
  std::vector<int> along;
  for (const auto& p : deep)
  {
    along.push_back(p[axis]);
  }
  std::sort(along.begin(), along.end());
  const int level = along[static_cast<std::size_t>(fraction * (along.size() - 1))];
  std::array<int, 3> best = deep.front();
  double bestD = 1e300;
  for (const auto& p : deep)
  {
    if (p[axis] != level)
    {
      continue;
    }
    double d = 0;
    for (int a = 0; a < 3; ++a)
    {
      d += a == axis ? 0 : (p[a] - centre[a]) * (p[a] - centre[a]);
    }
    if (d < bestD)
    {
      bestD = d;
      best = p;
    }
  }
  std::array<double, 3> point;
  mask->TransformIndexToPhysicalPoint(best[0], best[1], best[2], point.data());
  return point;
}
}

#endif

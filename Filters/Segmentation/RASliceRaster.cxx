#include "RASliceRaster.h"

#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkPolyData.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>

namespace ra
{
namespace seg
{
std::string RasterizeContours(vtkPolyData* contours,
  vtkImageData* grid,
  std::map<int, std::vector<std::uint8_t>>& slices)
{
  using Loop = std::vector<std::array<double, 2>>;
  int dims[3];
  grid->GetDimensions(dims);
  std::map<int, std::vector<Loop>> loops;
  vtkCellArray* lines = contours->GetLines();
  vtkIdType n = 0;
  const vtkIdType* ids = nullptr;
  for (lines->InitTraversal(); lines->GetNextCell(n, ids);)
  {
    if (n > 1 && ids[0] == ids[n - 1])
    {
      --n; // a closing repeat of the first point
    }
    if (n < 3)
    {
      std::ostringstream s;
      s << "a contour has " << n << " points; a closed contour needs 3";
      return s.str();
    }
    Loop loop;
    double zSum = 0, zMin = 1e300, zMax = -1e300;
    for (vtkIdType p = 0; p < n; ++p)
    {
      double x[3], ijk[3];
      contours->GetPoint(ids[p], x);
      grid->TransformPhysicalPointToContinuousIndex(x, ijk);
      loop.push_back({ ijk[0], ijk[1] });
      zSum += ijk[2];
      zMin = std::min(zMin, ijk[2]);
      zMax = std::max(zMax, ijk[2]);
    }
    const int k = static_cast<int>(std::lround(zSum / n));
    if (zMax - zMin > 0.5 || std::abs(zSum / n - k) > 0.25 || k < 0 || k >= dims[2])
    {
      std::ostringstream s;
      s << "a contour does not lie on a slice of the image (slice index " << zMin << " to " << zMax
        << ")";
      return s.str();
    }
    loops[k].push_back(loop);
  }
  // Slices edited down to no contour at all are listed by number: they become empty.
  if (vtkDataArray* cleared = contours->GetFieldData()->GetArray("ClearedSlices"))
  {
    for (vtkIdType i = 0; i < cleared->GetNumberOfTuples(); ++i)
    {
      const int k = static_cast<int>(cleared->GetTuple1(i));
      if (k < 0 || k >= dims[2])
      {
        std::ostringstream s;
        s << "a cleared slice (" << k << ") is outside the image's " << dims[2] << " slices";
        return s.str();
      }
      if (!loops.count(k))
      {
        slices[k].assign(static_cast<std::size_t>(dims[0]) * dims[1], 0);
      }
    }
  }
  for (const auto& slice : loops)
  {
    std::vector<std::uint8_t> region(static_cast<std::size_t>(dims[0]) * dims[1], 0);
    for (const Loop& loop : slice.second)
    {
      double lo[2] = { 1e300, 1e300 }, hi[2] = { -1e300, -1e300 };
      for (const auto& q : loop)
      {
        for (int a = 0; a < 2; ++a)
        {
          lo[a] = std::min(lo[a], q[a]);
          hi[a] = std::max(hi[a], q[a]);
        }
      }
      const int i0 = std::max(0, static_cast<int>(std::ceil(lo[0])));
      const int i1 = std::min(dims[0] - 1, static_cast<int>(std::floor(hi[0])));
      const int j0 = std::max(0, static_cast<int>(std::ceil(lo[1])));
      const int j1 = std::min(dims[1] - 1, static_cast<int>(std::floor(hi[1])));
      for (int j = j0; j <= j1; ++j)
      {
        for (int i = i0; i <= i1; ++i)
        {
          // Crossing count of a ray toward +i from the pixel centre.
          bool inside = false;
          for (std::size_t a = 0, b = loop.size() - 1; a < loop.size(); b = a++)
          {
            const auto& p = loop[a];
            const auto& q = loop[b];
            if ((p[1] > j) != (q[1] > j) && i < p[0] + (j - p[1]) * (q[0] - p[0]) / (q[1] - p[1]))
            {
              inside = !inside;
            }
          }
          if (inside)
          {
            region[i + static_cast<std::size_t>(dims[0]) * j] ^= 1;
          }
        }
      }
    }
    slices[slice.first] = std::move(region);
  }
  return std::string();
}

void RasterizeClosedSurface(const std::vector<std::array<double, 3>>& points,
  const std::vector<std::array<vtkIdType, 3>>& triangles,
  const std::array<int, 3>& dims,
  std::vector<std::uint8_t>& inside)
{
  using Point2 = std::array<double, 2>;
  const std::size_t sliceSize = static_cast<std::size_t>(dims[0]) * dims[1];
  inside.assign(sliceSize * dims[2], 0);
  // Where edge (a, b) meets the plane of coordinate `axis` = c, from the lower-numbered end so
  // that both triangles of the edge get the very same point.
  auto cut = [](const double* a, const double* b, int axis, double c, int n)
  {
    std::array<double, 3> x{};
    const double t = (c - a[axis]) / (b[axis] - a[axis]);
    for (int d = 0; d < n; ++d)
    {
      x[d] = a[d] + t * (b[d] - a[d]);
    }
    return x;
  };
  std::vector<std::vector<std::array<Point2, 2>>> segments(dims[2]);
  for (const auto& t : triangles)
  {
    double lo = 1e300, hi = -1e300;
    for (vtkIdType v : t)
    {
      lo = std::min(lo, points[v][2]);
      hi = std::max(hi, points[v][2]);
    }
    const int k0 = std::max(0, static_cast<int>(std::ceil(lo)));
    const int k1 = std::min(dims[2] - 1, static_cast<int>(std::floor(hi)));
    for (int k = k0; k <= k1; ++k)
    {
      std::array<Point2, 2> segment;
      int found = 0;
      for (int e = 0; e < 3; ++e)
      {
        vtkIdType a = t[e], b = t[(e + 1) % 3];
        if ((points[a][2] < k) == (points[b][2] < k))
        {
          continue;
        }
        if (b < a)
        {
          std::swap(a, b);
        }
        const auto x = cut(points[a].data(), points[b].data(), 2, k, 2);
        segment[found++] = { x[0], x[1] };
      }
      if (found == 2)
      {
        segments[k].push_back(segment);
      }
    }
  }
  std::vector<std::vector<double>> crossings(dims[1]);
  for (int k = 0; k < dims[2]; ++k)
  {
    for (auto& row : crossings)
    {
      row.clear();
    }
    for (const auto& s : segments[k])
    {
      const int j0 = std::max(0, static_cast<int>(std::ceil(std::min(s[0][1], s[1][1]))));
      const int j1 =
        std::min(dims[1] - 1, static_cast<int>(std::floor(std::max(s[0][1], s[1][1]))));
      for (int j = j0; j <= j1; ++j)
      {
        if ((s[0][1] < j) != (s[1][1] < j))
        {
          crossings[j].push_back(cut(s[0].data(), s[1].data(), 1, j, 1)[0]);
        }
      }
    }
    for (int j = 0; j < dims[1]; ++j)
    {
      auto& row = crossings[j];
      std::sort(row.begin(), row.end());
      std::uint8_t* line = inside.data() + k * sliceSize + static_cast<std::size_t>(dims[0]) * j;
      for (std::size_t c = 0; c + 1 < row.size(); c += 2)
      {
        const int i0 = std::max(0, static_cast<int>(std::ceil(row[c])));
        const int i1 = std::min(dims[0] - 1, static_cast<int>(std::ceil(row[c + 1])) - 1);
        for (int i = i0; i <= i1; ++i)
        {
          line[i] = 1;
        }
      }
    }
  }
}
} // namespace seg
} // namespace ra

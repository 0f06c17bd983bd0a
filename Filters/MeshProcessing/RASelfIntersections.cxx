#include "RASelfIntersections.h"

#include "RAMeshGeometry.h"

#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"

#include <algorithm>

namespace ra
{
namespace
{
/// Calls \a f(i, j, corner) for every intersecting pair (i < j; triangles marked in \a dead
/// left out), on every core, with the grid cell \a corner the pair is tested in: the grid is a
/// sorted list of (cell, triangle) entries, and each pair is tested only in the cell at the low
/// corner of its boxes' overlap. \a f is called from several threads at once.
template<typename F>
void ScanIntersectingPairs(const std::vector<Vec3>& points,
  const std::vector<std::array<int, 3>>& triangles,
  double cell,
  const std::vector<char>* dead,
  F&& f)
{
  const double inverse = 1.0 / std::max(cell, 1e-12);
  const size_t n = triangles.size();
  std::vector<Box> boxes(n);
  std::vector<std::array<int64_t, 3>> low(n);
  struct Entry
  {
    uint64_t Cell;
    int Triangle;
    bool operator<(const Entry& o) const
    {
      return Cell != o.Cell ? Cell < o.Cell : Triangle < o.Triangle;
    }
  };
  std::vector<Entry> entries;
  entries.reserve(8 * n);
  for (size_t i = 0; i < n; ++i)
  {
    if (dead && (*dead)[i])
    {
      continue;
    }
    boxes[i] =
      TriangleBox({ points[triangles[i][0]], points[triangles[i][1]], points[triangles[i][2]] });
    int64_t hi[3];
    for (int a = 0; a < 3; ++a)
    {
      low[i][a] = static_cast<int64_t>(std::floor(boxes[i].Min[a] * inverse));
      hi[a] = static_cast<int64_t>(std::floor(boxes[i].Max[a] * inverse));
    }
    for (int64_t z = low[i][2]; z <= hi[2]; ++z)
    {
      for (int64_t y = low[i][1]; y <= hi[1]; ++y)
      {
        for (int64_t x = low[i][0]; x <= hi[0]; ++x)
        {
          entries.push_back({ CellKey(x, y, z), static_cast<int>(i) });
        }
      }
    }
  }
  // Each triangle meets several others: its plane is taken once.
  std::vector<TrianglePlane> planes(n);
  vtkSMPTools::For(0,
    static_cast<vtkIdType>(n),
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType i = begin; i < end; ++i)
      {
        planes[i] =
          PlaneOf({ points[triangles[i][0]], points[triangles[i][1]], points[triangles[i][2]] });
      }
    });
  vtkSMPTools::Sort(entries.begin(), entries.end());
  std::vector<size_t> runs; // where each cell's entries start
  for (size_t e = 0; e < entries.size(); ++e)
  {
    if (e == 0 || entries[e].Cell != entries[e - 1].Cell)
    {
      runs.push_back(e);
    }
  }
  runs.push_back(entries.size());
  // A pair of overlapping boxes is tested in one cell, the low corner of their overlap. A cell
  // crowded by a cluster of small triangles is swept along x (only boxes whose x ranges meet
  // are paired), so its cost grows with the pairs that overlap, not with its count squared.
  constexpr size_t SweepAbove = 32;
  vtkSMPTools::For(0,
    static_cast<vtkIdType>(runs.size() - 1),
    [&](vtkIdType first, vtkIdType last)
    {
      std::vector<int> byX;
      auto test = [&](int i, int j, uint64_t here)
      {
        const int64_t corner[3] = { std::max(low[i][0], low[j][0]),
          std::max(low[i][1], low[j][1]),
          std::max(low[i][2], low[j][2]) };
        if (!boxes[i].Overlaps(boxes[j]) || CellKey(corner[0], corner[1], corner[2]) != here)
        {
          return;
        }
        const std::array<Vec3, 3> p = {
          points[triangles[i][0]], points[triangles[i][1]], points[triangles[i][2]]
        };
        const std::array<Vec3, 3> q = {
          points[triangles[j][0]], points[triangles[j][1]], points[triangles[j][2]]
        };
        if (TrianglesIntersect(triangles[i], p, planes[i], triangles[j], q, planes[j]))
        {
          f(i, j, corner);
        }
      };
      for (vtkIdType r = first; r < last; ++r)
      {
        const size_t begin = runs[r], end = runs[r + 1];
        const uint64_t here = entries[begin].Cell;
        if (end - begin <= SweepAbove)
        {
          for (size_t e = begin; e < end; ++e)
          {
            for (size_t g = e + 1; g < end; ++g)
            {
              test(entries[e].Triangle, entries[g].Triangle, here);
            }
          }
          continue;
        }
        byX.clear();
        for (size_t e = begin; e < end; ++e)
        {
          byX.push_back(entries[e].Triangle);
        }
        std::sort(byX.begin(),
          byX.end(),
          [&](int a, int b)
          { return boxes[a].Min.X != boxes[b].Min.X ? boxes[a].Min.X < boxes[b].Min.X : a < b; });
        for (size_t e = 0; e < byX.size(); ++e)
        {
          const int i = byX[e];
          for (size_t g = e + 1; g < byX.size() && boxes[byX[g]].Min.X <= boxes[i].Max.X; ++g)
          {
            // The earlier triangle first, as in the cell's own order.
            const int j = byX[g];
            test(std::min(i, j), std::max(i, j), here);
          }
        }
      }
    });
}
}

size_t CountSelfIntersections(const std::vector<Vec3>& points,
  const std::vector<std::array<int, 3>>& triangles,
  double cell)
{
  vtkSMPThreadLocal<size_t> found;
  ScanIntersectingPairs(
    points, triangles, cell, nullptr, [&](int, int, const int64_t*) { ++found.Local(); });
  size_t total = 0;
  for (size_t c : found)
  {
    total += c;
  }
  return total;
}

std::vector<IntersectingPair> SortedIntersectingPairs(const std::vector<Vec3>& points,
  const std::vector<std::array<int, 3>>& triangles,
  double cell,
  const std::vector<char>* dead)
{
  // A one-core search that queries each triangle's cells (z, y, x) before listing it meets the
  // pairs by the later triangle, then by the first of its cells that lists the earlier one,
  // which is the low corner of their cells' overlap, then by the earlier triangle.
  vtkSMPThreadLocal<std::vector<IntersectingPair>> found;
  ScanIntersectingPairs(points,
    triangles,
    cell,
    dead,
    [&](int i, int j, const int64_t* corner)
    {
      found.Local().push_back(
        { std::max(i, j), std::min(i, j), { corner[0], corner[1], corner[2] } });
    });
  std::vector<IntersectingPair> all;
  for (const std::vector<IntersectingPair>& some : found)
  {
    all.insert(all.end(), some.begin(), some.end());
  }
  std::sort(all.begin(), all.end());
  return all;
}

std::vector<std::pair<int, int>> IntersectingPairs(const std::vector<Vec3>& points,
  const std::vector<std::array<int, 3>>& triangles,
  double cell,
  const std::vector<char>* dead)
{
  std::vector<std::pair<int, int>> pairs;
  for (const IntersectingPair& x : SortedIntersectingPairs(points, triangles, cell, dead))
  {
    pairs.push_back({ x.Later, x.Earlier });
  }
  return pairs;
}

IntersectingPair KeyedPair(int i, int j, const Box& boxI, const Box& boxJ, double cell)
{
  const double inverse = 1.0 / std::max(cell, 1e-12);
  IntersectingPair pair;
  pair.Later = std::max(i, j);
  pair.Earlier = std::min(i, j);
  for (int k = 0; k < 3; ++k)
  {
    pair.Corner[k] = std::max(static_cast<int64_t>(std::floor(boxI.Min[k] * inverse)),
      static_cast<int64_t>(std::floor(boxJ.Min[k] * inverse)));
  }
  return pair;
}

std::size_t FindIntersectingTriangles(const std::vector<std::array<double, 3>>& points,
  const std::vector<std::array<int, 3>>& triangles,
  std::vector<char>& intersecting)
{
  std::vector<Vec3> x;
  x.reserve(points.size());
  double edges = 0;
  for (const auto& p : points)
  {
    x.emplace_back(p[0], p[1], p[2]);
  }
  for (const auto& t : triangles)
  {
    edges += Distance(x[t[0]], x[t[1]]);
  }
  intersecting.assign(triangles.size(), 0);
  // Cells about a mean edge wide hold a few triangles each.
  const auto pairs =
    IntersectingPairs(x, triangles, triangles.empty() ? 1.0 : edges / triangles.size(), nullptr);
  for (const auto& pair : pairs)
  {
    intersecting[pair.first] = intersecting[pair.second] = 1;
  }
  return pairs.size();
}
}

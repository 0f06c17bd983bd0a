#include "RASelfIntersections.h"

#include "RAMeshGeometry.h"

namespace ra
{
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
  std::size_t pairs = 0;
  // Cells about a mean edge wide hold a few triangles each.
  ForEachIntersectingPair(x,
    triangles,
    triangles.empty() ? 1.0 : edges / triangles.size(),
    nullptr,
    [&](int i, int j)
    {
      intersecting[i] = intersecting[j] = 1;
      ++pairs;
    });
  return pairs;
}
}

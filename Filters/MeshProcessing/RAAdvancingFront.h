// Advancing-front triangulation of a closed virtual geometry (paper §5.2; private to the module).
#ifndef RAAdvancingFront_h
#define RAAdvancingFront_h

#include "RASizingField.h"
#include "RAVirtualGeometry.h"

#include <array>
#include <string>
#include <vector>

namespace ra
{
/// Covers the surface of \a geometry with triangles of the edge lengths \a sizing asks, grown from
/// a seed triangle in each connected part (\a seedChoice picks where: 0, 1, 2... spread over the
/// part). Returns false (with the reason in \a why) when the front gets stuck; the partial mesh is
/// then left in \a points / \a triangles. \a locations gets the flat triangle each point was
/// placed on (a hint for locating it again).
bool AdvancingFrontTriangulation(const VirtualGeometry& geometry,
  const SizingField& sizing,
  int seedChoice,
  std::vector<Vec3>& points,
  std::vector<std::array<int, 3>>& triangles,
  std::vector<int>& locations,
  std::string& why);
}

#endif

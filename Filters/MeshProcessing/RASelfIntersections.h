// The mesh-processing module's self-intersection search, for other modules: a grid of triangles
// and exact closed-triangle tests (the ones the simplification and the remeshing use). Unlike
// vtkRAMeshQuality's CGAL count it needs no valid 2-manifold and builds no CGAL mesh, so it suits
// a mesh checked after every small change.
#ifndef RASelfIntersections_h
#define RASelfIntersections_h

#include "RapidAnatomyFiltersMeshProcessingModule.h"

#include <array>
#include <vector>

namespace ra
{
/// Marks in \a intersecting (resized to the triangle count) every triangle that meets another
/// other than along the corners or the edge they share; returns the number of such pairs.
RAPIDANATOMYFILTERSMESHPROCESSING_EXPORT std::size_t FindIntersectingTriangles(
  const std::vector<std::array<double, 3>>& points,
  const std::vector<std::array<int, 3>>& triangles,
  std::vector<char>& intersecting);
}

#endif

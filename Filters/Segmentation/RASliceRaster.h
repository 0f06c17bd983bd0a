// Private: closed planar contours (patient mm), or a closed surface, back onto an image grid.
#ifndef RASliceRaster_h
#define RASliceRaster_h

#include "vtkType.h"

#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

class vtkImageData;
class vtkPolyData;

namespace ra
{
namespace seg
{
/// For every slice (k plane of \a grid) that a loop of \a contours lies on, the pixels whose
/// centres are inside an odd number of that slice's loops (holes are loops inside loops), row by
/// row. Returns the problem in words (a loop of fewer than 3 points, a loop off the slices), or
/// an empty string.
/// Slices listed in the field data array "ClearedSlices" (edited down to no contour) come
/// back empty.
std::string RasterizeContours(vtkPolyData* contours,
  vtkImageData* grid,
  std::map<int, std::vector<std::uint8_t>>& slices);

/// The voxels of a box of \a dims whose centres are inside a closed triangle surface, given in
/// the box's continuous voxel coordinates (voxel (i, j, k)'s centre at (i, j, k)): each slice
/// k takes the surface's cut by the plane z = k, each row j of it the crossings of that cut
/// with y = j, filled by parity. Half-open rules (a point exactly on a plane counts as above
/// it) and edge cuts computed from the edge's lower-numbered end make a shared edge cross
/// once, so a watertight surface gives pairs. Out: \a inside, i fastest, 1 inside.
void RasterizeClosedSurface(const std::vector<std::array<double, 3>>& points,
  const std::vector<std::array<vtkIdType, 3>>& triangles,
  const std::array<int, 3>& dims,
  std::vector<std::uint8_t>& inside);
} // namespace seg
} // namespace ra

#endif

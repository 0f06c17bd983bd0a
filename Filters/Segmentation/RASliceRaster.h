// Private: closed planar contours (patient mm) back onto the slices of an image grid.
#ifndef RASliceRaster_h
#define RASliceRaster_h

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
} // namespace seg
} // namespace ra

#endif

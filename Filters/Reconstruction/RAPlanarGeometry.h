// Plane geometry of contour points (private to the module), shared by the slice-pair
// triangulation and its contact search.
#ifndef RAPlanarGeometry_h
#define RAPlanarGeometry_h

#include "vtkRAContourStack.h"

#include <algorithm>

namespace ra
{
namespace planar
{
using P2 = vtkRAContourStack::Point2;

inline double Distance2(const P2& a, const P2& b)
{
  const double dx = a[0] - b[0], dy = a[1] - b[1];
  return dx * dx + dy * dy;
}

inline double SegmentDistance2(const P2& p, const P2& a, const P2& b)
{
  const double dx = b[0] - a[0], dy = b[1] - a[1];
  const double len2 = dx * dx + dy * dy;
  double t = len2 > 0 ? ((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / len2 : 0.0;
  t = std::min(1.0, std::max(0.0, t));
  const double ex = p[0] - a[0] - t * dx, ey = p[1] - a[1] - t * dy;
  return ex * ex + ey * ey;
}

inline double Cross(const P2& o, const P2& a, const P2& b)
{
  return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
}

}
}

#endif

// Geometric checks on planar contours shared by the reconstruction tests.
#ifndef RAContourChecks_h
#define RAContourChecks_h

#include "RATestSupport.h"

#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"

#include <map>

namespace ratest
{
/// Signed area of a loop seen from \a n (positive: counter-clockwise).
inline double SignedArea(const std::vector<std::array<double, 3>>& loop, const double n[3])
{
  double c[3] = { 0, 0, 0 };
  for (size_t i = 0; i < loop.size(); ++i)
  {
    const auto& p = loop[i];
    const auto& q = loop[(i + 1) % loop.size()];
    c[0] += p[1] * q[2] - p[2] * q[1];
    c[1] += p[2] * q[0] - p[0] * q[2];
    c[2] += p[0] * q[1] - p[1] * q[0];
  }
  return 0.5 * (c[0] * n[0] + c[1] * n[1] + c[2] * n[2]);
}

/// Number of pairs of non-adjacent segments that intersect or touch, over all loops of each
/// slice (2-D, in the slice plane spanned by \a u and \a v).
inline int CountCrossings(vtkPolyData* contours, const double u[3], const double v[3])
{
  const auto loops = Loops(contours);
  vtkDataArray* slice = contours->GetCellData()->GetArray("SliceIndex");
  std::map<int, std::vector<std::array<double, 4>>> segments;  // x0 y0 x1 y1, per slice
  std::map<int, std::vector<std::pair<size_t, size_t>>> owner; // (loop, index in loop)
  for (size_t c = 0; c < loops.size(); ++c)
  {
    const int k = static_cast<int>(slice->GetComponent(c, 0));
    const auto& l = loops[c];
    for (size_t i = 0; i < l.size(); ++i)
    {
      const auto& p = l[i];
      const auto& q = l[(i + 1) % l.size()];
      auto dot = [](const std::array<double, 3>& a, const double* b)
      { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; };
      segments[k].push_back({ dot(p, u), dot(p, v), dot(q, u), dot(q, v) });
      owner[k].push_back({ c, i });
    }
  }
  auto orient = [](double ax, double ay, double bx, double by, double cx, double cy)
  { return (bx - ax) * (cy - ay) - (by - ay) * (cx - ax); };
  int crossings = 0;
  for (auto& kv : segments)
  {
    const auto& s = kv.second;
    const auto& o = owner[kv.first];
    for (size_t a = 0; a < s.size(); ++a)
    {
      for (size_t b = a + 1; b < s.size(); ++b)
      {
        if (o[a].first == o[b].first)
        {
          const size_t n = loops[o[a].first].size();
          const size_t d = (o[b].second + n - o[a].second) % n;
          if (d == 1 || d == n - 1)
          {
            continue; // neighbours share a vertex by construction
          }
        }
        const auto& p = s[a];
        const auto& q = s[b];
        const double d1 = orient(p[0], p[1], p[2], p[3], q[0], q[1]);
        const double d2 = orient(p[0], p[1], p[2], p[3], q[2], q[3]);
        const double d3 = orient(q[0], q[1], q[2], q[3], p[0], p[1]);
        const double d4 = orient(q[0], q[1], q[2], q[3], p[2], p[3]);
        if (d1 == 0 && d2 == 0)
        {
          // Collinear: they meet only if their extents overlap.
          const bool overlapX = std::max(p[0], p[2]) >= std::min(q[0], q[2]) &&
            std::max(q[0], q[2]) >= std::min(p[0], p[2]);
          const bool overlapY = std::max(p[1], p[3]) >= std::min(q[1], q[3]) &&
            std::max(q[1], q[3]) >= std::min(p[1], p[3]);
          crossings += overlapX && overlapY;
        }
        else if (d1 * d2 <= 0 && d3 * d4 <= 0)
        {
          ++crossings;
        }
      }
    }
  }
  return crossings;
}
}

#endif

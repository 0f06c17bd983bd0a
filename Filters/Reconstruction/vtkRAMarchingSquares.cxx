#include "vtkRAMarchingSquares.h"

#include <algorithm>
#include <cstdint>

namespace
{
// Crossings closer than this (in grid units) to a node are pushed off it, so that loops meeting at
// a node that lies exactly on the iso value stay apart.
constexpr double NodeMargin = 1e-3;
} // namespace

std::vector<vtkRAMarchingSquares::Loop> vtkRAMarchingSquares::Extract(const float* f,
  int w,
  int h,
  double iso,
  int offsetX,
  int offsetY)
{
  std::vector<Loop> loops;
  if (w < 2 || h < 2)
  {
    return loops;
  }
  const size_t n = static_cast<size_t>(w) * h;
  // Crossing point ids on horizontal edges (i,j)-(i+1,j) and vertical edges (i,j)-(i,j+1).
  std::vector<int32_t> hId(n, -1), vId(n, -1);
  std::vector<std::array<double, 2>> pts;
  std::vector<int32_t> next;

  auto crossing = [&](double a, double b)
  {
    const double t = (iso - a) / (b - a);
    return std::min(std::max(t, NodeMargin), 1.0 - NodeMargin);
  };
  auto hPoint = [&](int i, int j)
  {
    int32_t& id = hId[static_cast<size_t>(j) * w + i];
    if (id < 0)
    {
      const size_t k = static_cast<size_t>(j) * w + i;
      id = static_cast<int32_t>(pts.size());
      pts.push_back({ (i + offsetX) + crossing(f[k], f[k + 1]), static_cast<double>(j + offsetY) });
      next.push_back(-1);
    }
    return id;
  };
  auto vPoint = [&](int i, int j)
  {
    int32_t& id = vId[static_cast<size_t>(j) * w + i];
    if (id < 0)
    {
      const size_t k = static_cast<size_t>(j) * w + i;
      id = static_cast<int32_t>(pts.size());
      pts.push_back({ static_cast<double>(i + offsetX), (j + offsetY) + crossing(f[k], f[k + w]) });
      next.push_back(-1);
    }
    return id;
  };

  for (int j = 0; j + 1 < h; ++j)
  {
    const float* row = f + static_cast<size_t>(j) * w;
    for (int i = 0; i + 1 < w; ++i)
    {
      const double c[4] = { row[i], row[i + 1], row[i + 1 + w], row[i + w] };
      const bool in[4] = { c[0] > iso, c[1] > iso, c[2] > iso, c[3] > iso };
      const int mask = in[0] | (in[1] << 1) | (in[2] << 2) | (in[3] << 3);
      if (mask == 0 || mask == 15)
      {
        continue;
      }
      // Edge e runs from corner e to corner e+1 counter-clockwise around the cell. A segment
      // starts where that walk leaves the region (inside -> outside) and ends where it re-enters,
      // which keeps the region on the segment's left.
      auto edgePoint = [&](int e)
      {
        switch (e)
        {
          case 0:
            return hPoint(i, j);
          case 1:
            return vPoint(i + 1, j);
          case 2:
            return hPoint(i, j + 1);
          default:
            return vPoint(i, j);
        }
      };
      if (mask == 5 || mask == 10)
      {
        // Saddle: joined diagonally when the centre is inside, which separates the two outside
        // corners; the exits then pair with the next entry counter-clockwise, else the previous.
        const bool joined = (c[0] + c[1] + c[2] + c[3]) * 0.25 > iso;
        for (int e = 0; e < 4; ++e)
        {
          if (in[e] && !in[(e + 1) % 4])
          {
            const int end = joined ? (e + 1) % 4 : (e + 3) % 4;
            next[edgePoint(e)] = edgePoint(end);
          }
        }
        continue;
      }
      int start = -1, end = -1;
      for (int e = 0; e < 4; ++e)
      {
        if (in[e] && !in[(e + 1) % 4])
        {
          start = e;
        }
        else if (!in[e] && in[(e + 1) % 4])
        {
          end = e;
        }
      }
      next[edgePoint(start)] = edgePoint(end);
    }
  }

  std::vector<char> used(pts.size(), 0);
  for (size_t s = 0; s < pts.size(); ++s)
  {
    if (used[s])
    {
      continue;
    }
    Loop loop;
    int32_t p = static_cast<int32_t>(s);
    while (p >= 0 && !used[p])
    {
      used[p] = 1;
      loop.push_back(pts[p]);
      p = next[p];
    }
    if (loop.size() >= 3)
    {
      loops.push_back(std::move(loop));
    }
  }
  return loops;
}

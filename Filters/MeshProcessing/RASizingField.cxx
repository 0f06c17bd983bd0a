#include "RASizingField.h"

#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"

#include <algorithm>
#include <cmath>
#include <queue>
#include <unordered_map>

namespace ra
{
namespace
{
/// Each vertex's neighbours across an edge, with the edge's length.
std::vector<std::vector<std::pair<int, double>>> EdgesByVertex(const std::vector<Vec3>& p,
  const std::vector<std::array<int, 3>>& triangles)
{
  std::vector<std::vector<std::pair<int, double>>> edges(p.size());
  for (const auto& t : triangles)
  {
    for (int k = 0; k < 3; ++k)
    {
      const int a = t[k], b = t[(k + 1) % 3];
      if (a < b)
      {
        const double length = Distance(p[a], p[b]);
        edges[a].push_back({ b, length });
        edges[b].push_back({ a, length });
      }
    }
  }
  return edges;
}
}

void SizingField::GradeByCurvature(const VirtualGeometry& geometry,
  double maxTurn,
  double minimum,
  double gradation)
{
  const std::vector<Vec3>& p = geometry.Points();
  const std::vector<Vec3>& n = geometry.Normals();
  this->Corners = geometry.Triangles();
  minimum = std::min(minimum, this->Largest);
  this->Vertex.assign(p.size(), this->Largest);
  const auto edges = EdgesByVertex(p, this->Corners);
  // The normals' turn is measured between each vertex and those half to one target edge away
  // (found by a walk over the mesh's edges, so the far side of a thin fin counts only round its
  // rim): over shorter distances the smoothed normals' noise on a fine reconstruction would pass
  // for curvature.
  const double reach = this->Largest, inner = 0.5 * this->Largest;
  // Each vertex's walk is its own: on all cores, with a visited mark per thread.
  vtkSMPThreadLocal<std::vector<int>> seenLocal, stackLocal;
  vtkSMPTools::For(0,
    static_cast<vtkIdType>(p.size()),
    [&](vtkIdType begin, vtkIdType end)
    {
      std::vector<int>& seen = seenLocal.Local();
      std::vector<int>& stack = stackLocal.Local();
      if (seen.size() != p.size())
      {
        seen.assign(p.size(), -1);
      }
      for (vtkIdType v = begin; v < end; ++v)
      {
        double rate = 0; // radians per mm
        stack.assign(1, static_cast<int>(v));
        seen[v] = static_cast<int>(v);
        while (!stack.empty())
        {
          const int u = stack.back();
          stack.pop_back();
          const double d = Distance(p[u], p[v]);
          if (d >= inner)
          {
            // The angle between the normals, from the chord of the unit circle (stable for
            // small turns, where acos of the dot product is not).
            rate = std::max(rate, 2 * std::asin(std::min(1.0, 0.5 * Distance(n[u], n[v]))) / d);
          }
          for (const auto& e : edges[u])
          {
            if (seen[e.first] != static_cast<int>(v) && Distance(p[e.first], p[v]) <= reach)
            {
              seen[e.first] = static_cast<int>(v);
              stack.push_back(e.first);
            }
          }
        }
        if (rate > 0)
        {
          this->Vertex[v] = std::clamp(maxTurn / rate, minimum, this->Largest);
        }
      }
    });
  this->LimitGrowth(geometry, gradation);
}

void SizingField::RefineAround(const VirtualGeometry& geometry,
  const std::vector<Vec3>& spots,
  double radius,
  double size,
  double gradation)
{
  const std::vector<Vec3>& p = geometry.Points();
  if (this->IsUniform())
  {
    this->Corners = geometry.Triangles();
    this->Vertex.assign(p.size(), this->Largest);
  }
  // The spots in a hashed grid of cells one radius wide: a vertex looks at its cell's
  // neighbours only (a graded try can leave thousands of input vertices off a noisy surface).
  const double radius2 = radius * radius, inverse = 1.0 / radius;
  auto cell = [inverse](double c) { return static_cast<int64_t>(std::floor(c * inverse)); };
  auto key = [](int64_t i, int64_t j, int64_t k)
  {
    return (static_cast<uint64_t>(i) * 73856093u) ^ (static_cast<uint64_t>(j) * 19349663u) ^
      (static_cast<uint64_t>(k) * 83492791u);
  };
  std::unordered_map<uint64_t, std::vector<int>> grid;
  for (size_t s = 0; s < spots.size(); ++s)
  {
    grid[key(cell(spots[s].X), cell(spots[s].Y), cell(spots[s].Z))].push_back(static_cast<int>(s));
  }
  vtkSMPTools::For(0,
    static_cast<vtkIdType>(p.size()),
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType v = begin; v < end; ++v)
      {
        const int64_t i = cell(p[v].X), j = cell(p[v].Y), k = cell(p[v].Z);
        bool near = false;
        for (int64_t di = -1; di <= 1 && !near; ++di)
          for (int64_t dj = -1; dj <= 1 && !near; ++dj)
            for (int64_t dk = -1; dk <= 1 && !near; ++dk)
            {
              const auto it = grid.find(key(i + di, j + dj, k + dk));
              if (it != grid.end())
              {
                for (int s : it->second)
                {
                  near = near || Norm2(p[v] - spots[s]) <= radius2;
                }
              }
            }
        if (near)
        {
          this->Vertex[v] = std::min(this->Vertex[v], size);
        }
      }
    });
  this->LimitGrowth(geometry, gradation);
}

void SizingField::LimitGrowth(const VirtualGeometry& geometry, double gradation)
{
  const std::vector<Vec3>& p = geometry.Points();
  const auto edges = EdgesByVertex(p, this->Corners);
  // Gradation: size(v) <= size(u) + gradation * path(u, v), smallest first (Dijkstra).
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
  for (size_t v = 0; v < p.size(); ++v)
  {
    queue.push({ this->Vertex[v], static_cast<int>(v) });
  }
  while (!queue.empty())
  {
    const auto [size, v] = queue.top();
    queue.pop();
    if (size > this->Vertex[v])
    {
      continue; // a stale entry
    }
    for (const auto& [u, length] : edges[v])
    {
      const double limit = size + gradation * length;
      if (limit < this->Vertex[u])
      {
        this->Vertex[u] = limit;
        queue.push({ limit, u });
      }
    }
  }
}

double SizingField::At(int triangle) const
{
  if (this->IsUniform() || triangle < 0)
  {
    return this->Largest;
  }
  const auto& t = this->Corners[triangle];
  return (this->Vertex[t[0]] + this->Vertex[t[1]] + this->Vertex[t[2]]) / 3.0;
}

double SizingField::At(const VirtualGeometry::Location& at) const
{
  if (this->IsUniform() || at.Triangle < 0)
  {
    return this->Largest;
  }
  const auto& t = this->Corners[at.Triangle];
  return at.U * this->Vertex[t[0]] + at.V * this->Vertex[t[1]] + at.W * this->Vertex[t[2]];
}

double SizingField::ExpectedTriangles(const VirtualGeometry& geometry) const
{
  const auto& p = geometry.Points();
  double count = 0;
  for (size_t f = 0; f < geometry.Triangles().size(); ++f)
  {
    const auto& t = geometry.Triangles()[f];
    const double s = this->At(static_cast<int>(f));
    count += 0.5 * Norm(AreaVector(p[t[0]], p[t[1]], p[t[2]])) / (std::sqrt(3.0) / 4.0 * s * s);
  }
  return count;
}
}

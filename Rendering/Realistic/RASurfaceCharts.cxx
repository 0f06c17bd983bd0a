#include "RASurfaceCharts.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkIdList.h"
#include "vtkMath.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numeric>
#include <utility>
#include <vector>

namespace ra
{
namespace
{
using Vec = std::array<double, 3>;
using Triangle = std::array<vtkIdType, 3>;

/// The six chart directions, and for each an in-plane basis (u, v) with u x v = direction.
struct Direction
{
  Vec D, U, V;
};
const std::array<Direction, 6> Directions = { {
  { { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } },
  { { -1, 0, 0 }, { 0, 0, 1 }, { 0, 1, 0 } },
  { { 0, 1, 0 }, { 0, 0, 1 }, { 1, 0, 0 } },
  { { 0, -1, 0 }, { 1, 0, 0 }, { 0, 0, 1 } },
  { { 0, 0, 1 }, { 1, 0, 0 }, { 0, 1, 0 } },
  { { 0, 0, -1 }, { 0, 1, 0 }, { 1, 0, 0 } },
} };

double Dot(const Vec& a, const Vec& b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

std::vector<Triangle> Triangles(vtkPolyData* mesh)
{
  std::vector<Triangle> out;
  vtkCellArray* polys = mesh->GetPolys();
  vtkNew<vtkIdList> ids;
  for (polys->InitTraversal(); polys->GetNextCell(ids);)
  {
    if (ids->GetNumberOfIds() == 3)
    {
      out.push_back({ ids->GetId(0), ids->GetId(1), ids->GetId(2) });
    }
  }
  return out;
}

Vec FaceNormal(vtkPolyData* mesh, const Triangle& t)
{
  double a[3], b[3], c[3], e1[3], e2[3], n[3];
  mesh->GetPoint(t[0], a);
  mesh->GetPoint(t[1], b);
  mesh->GetPoint(t[2], c);
  vtkMath::Subtract(b, a, e1);
  vtkMath::Subtract(c, a, e2);
  vtkMath::Cross(e1, e2, n);
  vtkMath::Normalize(n);
  return { n[0], n[1], n[2] };
}

/// Faces across each edge of each face (-1 at a border or a non-manifold edge).
std::vector<std::array<vtkIdType, 3>> FaceNeighbours(const std::vector<Triangle>& faces)
{
  std::map<std::pair<vtkIdType, vtkIdType>, std::vector<std::pair<vtkIdType, int>>> edges;
  for (vtkIdType f = 0; f < static_cast<vtkIdType>(faces.size()); ++f)
  {
    for (int k = 0; k < 3; ++k)
    {
      const vtkIdType a = faces[f][k], b = faces[f][(k + 1) % 3];
      edges[{ std::min(a, b), std::max(a, b) }].push_back({ f, k });
    }
  }
  std::vector<std::array<vtkIdType, 3>> out(faces.size(), { -1, -1, -1 });
  for (const auto& [edge, sides] : edges)
  {
    if (sides.size() == 2)
    {
      out[sides[0].first][sides[0].second] = sides[1].first;
      out[sides[1].first][sides[1].second] = sides[0].first;
    }
  }
  return out;
}

/// Connected runs of faces of one direction: the charts, numbered from 0.
std::vector<int> Components(const std::vector<int>& direction,
  const std::vector<std::array<vtkIdType, 3>>& neighbours)
{
  std::vector<int> chart(direction.size(), -1);
  int charts = 0;
  std::vector<vtkIdType> stack;
  for (vtkIdType seed = 0; seed < static_cast<vtkIdType>(direction.size()); ++seed)
  {
    if (chart[seed] >= 0)
    {
      continue;
    }
    chart[seed] = charts;
    stack.push_back(seed);
    while (!stack.empty())
    {
      const vtkIdType f = stack.back();
      stack.pop_back();
      for (vtkIdType g : neighbours[f])
      {
        if (g >= 0 && chart[g] < 0 && direction[g] == direction[f])
        {
          chart[g] = charts;
          stack.push_back(g);
        }
      }
    }
    ++charts;
  }
  return chart;
}

/// Area-weighted percentile of values.
double Percentile(std::vector<std::pair<double, double>> valueArea, double q)
{
  std::sort(valueArea.begin(), valueArea.end());
  const double total = std::accumulate(valueArea.begin(),
    valueArea.end(),
    0.0,
    [](double s, const std::pair<double, double>& v) { return s + v.second; });
  double seen = 0;
  for (const auto& [value, area] : valueArea)
  {
    seen += area;
    if (seen >= q * total)
    {
      return value;
    }
  }
  return valueArea.empty() ? 0 : valueArea.back().first;
}
} // namespace

vtkSmartPointer<vtkPolyData> ProjectCharts(vtkPolyData* mesh,
  const ChartOptions& options,
  ChartSummary* summary)
{
  const std::vector<Triangle> faces = Triangles(mesh);
  const auto neighbours = FaceNeighbours(faces);
  const double minCos = std::cos(vtkMath::RadiansFromDegrees(options.MaxAngleDegrees));
  std::vector<Vec> normals(faces.size());
  std::vector<int> direction(faces.size());
  for (std::size_t f = 0; f < faces.size(); ++f)
  {
    normals[f] = FaceNormal(mesh, faces[f]);
    int best = 0;
    for (int d = 1; d < 6; ++d)
    {
      best = Dot(normals[f], Directions[d].D) > Dot(normals[f], Directions[best].D) ? d : best;
    }
    direction[f] = best;
  }
  const auto allowed = [&](std::size_t f, int d)
  { return Dot(normals[f], Directions[d].D) >= minCos; };

  // Majority smoothing: ragged borders between directions become straight, islands vanish.
  for (int pass = 0; pass < options.SmoothingPasses; ++pass)
  {
    bool changed = false;
    for (std::size_t f = 0; f < faces.size(); ++f)
    {
      std::array<int, 6> votes{};
      for (vtkIdType g : neighbours[f])
      {
        if (g >= 0)
        {
          ++votes[direction[g]];
        }
      }
      const int top =
        static_cast<int>(std::max_element(votes.begin(), votes.end()) - votes.begin());
      if (top != direction[f] && votes[top] >= 2 && allowed(f, top))
      {
        direction[f] = top;
        changed = true;
      }
    }
    if (!changed)
    {
      break;
    }
  }

  // Charts too small to show texture are merged into a neighbouring chart the angle allows.
  std::vector<int> chart = Components(direction, neighbours);
  bool merged = true;
  for (int pass = 0; merged && pass < options.MergePasses; ++pass)
  {
    merged = false;
    const int charts = 1 + *std::max_element(chart.begin(), chart.end());
    std::vector<int> size(charts, 0);
    for (int c : chart)
    {
      ++size[c];
    }
    for (std::size_t f = 0; f < faces.size(); ++f)
    {
      if (size[chart[f]] >= options.MinChartFaces)
      {
        continue;
      }
      for (vtkIdType g : neighbours[f])
      {
        if (g >= 0 && chart[g] != chart[f] && size[chart[g]] > size[chart[f]] &&
          allowed(f, direction[g]))
        {
          direction[f] = direction[g];
          merged = true;
          break;
        }
      }
    }
    if (merged)
    {
      chart = Components(direction, neighbours);
    }
  }

  // Each vertex once per chart it touches, projected on that chart's plane.
  auto out = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  vtkPointData* inPD = mesh->GetPointData();
  vtkPointData* outPD = out->GetPointData();
  outPD->CopyTCoordsOff();
  outPD->CopyTangentsOff();
  outPD->CopyAllocate(inPD, mesh->GetNumberOfPoints());
  vtkNew<vtkFloatArray> tcoords;
  tcoords->SetName("TCoords");
  tcoords->SetNumberOfComponents(2);
  vtkNew<vtkFloatArray> tangents;
  tangents->SetName("Tangents");
  tangents->SetNumberOfComponents(3);
  vtkDataArray* pointNormals = inPD->GetNormals();
  std::map<std::pair<vtkIdType, int>, vtkIdType> split;
  vtkNew<vtkCellArray> polys;
  for (std::size_t f = 0; f < faces.size(); ++f)
  {
    const Direction& axis = Directions[direction[f]];
    vtkIdType ids[3];
    for (int k = 0; k < 3; ++k)
    {
      const vtkIdType v = faces[f][k];
      const auto [it, added] = split.try_emplace({ v, chart[f] }, points->GetNumberOfPoints());
      ids[k] = it->second;
      if (!added)
      {
        continue;
      }
      double p[3];
      mesh->GetPoint(v, p);
      points->InsertNextPoint(p);
      outPD->CopyData(inPD, v, it->second);
      const Vec x = { p[0], p[1], p[2] };
      tcoords->InsertNextTuple2(Dot(x, axis.U) * options.Scale, Dot(x, axis.V) * options.Scale);
      Vec n = normals[f];
      if (pointNormals)
      {
        pointNormals->GetTuple(v, n.data());
      }
      Vec t = axis.U;
      const double along = Dot(t, n);
      for (int a = 0; a < 3; ++a)
      {
        t[a] -= along * n[a];
      }
      if (vtkMath::Normalize(t.data()) < 1e-9)
      {
        t = axis.V; // the normal along u: any direction in the plane will do
      }
      tangents->InsertNextTuple(t.data());
    }
    polys->InsertNextCell(3, ids);
  }
  out->SetPoints(points);
  out->SetPolys(polys);
  outPD->SetTCoords(tcoords);
  outPD->SetTangents(tangents);
  out->GetCellData()->PassData(mesh->GetCellData());
  out->GetFieldData()->PassData(mesh->GetFieldData());
  if (summary)
  {
    summary->Charts = 1 + *std::max_element(chart.begin(), chart.end());
    summary->SeamEdges = 0;
    for (std::size_t f = 0; f < faces.size(); ++f)
    {
      for (vtkIdType g : neighbours[f])
      {
        summary->SeamEdges += g > static_cast<vtkIdType>(f) && chart[g] != chart[f];
      }
    }
  }
  return out;
}

TextureStretch MeasureTextureStretch(vtkPolyData* textured)
{
  TextureStretch result;
  vtkDataArray* uv = textured->GetPointData()->GetTCoords();
  if (!uv)
  {
    return result;
  }
  std::vector<std::pair<double, double>> stretch, density;
  double total = 0, over = 0;
  for (const Triangle& t : Triangles(textured))
  {
    double p[3][3];
    for (int k = 0; k < 3; ++k)
    {
      textured->GetPoint(t[k], p[k]);
    }
    double e1[3], e2[3], n[3];
    vtkMath::Subtract(p[1], p[0], e1);
    vtkMath::Subtract(p[2], p[0], e2);
    vtkMath::Cross(e1, e2, n);
    const double area = 0.5 * vtkMath::Norm(n);
    const double l1 = vtkMath::Norm(e1);
    if (area <= 0 || l1 <= 0)
    {
      continue;
    }
    // The triangle in its own plane: x along e1, y across it.
    const double x2 = vtkMath::Dot(e2, e1) / l1, y2 = 2 * area / l1;
    const double u0 = uv->GetComponent(t[0], 0), v0 = uv->GetComponent(t[0], 1);
    const double du1 = uv->GetComponent(t[1], 0) - u0, dv1 = uv->GetComponent(t[1], 1) - v0;
    const double du2 = uv->GetComponent(t[2], 0) - u0, dv2 = uv->GetComponent(t[2], 1) - v0;
    // Jacobian of (x, y) -> (u, v): [du/dx du/dy; dv/dx dv/dy].
    const double a = du1 / l1, b = (du2 - a * x2) / y2;
    const double c = dv1 / l1, d = (dv2 - c * x2) / y2;
    // Singular values of [a b; c d].
    const double s = a * a + b * b + c * c + d * d;
    const double det = std::abs(a * d - b * c);
    const double root = std::sqrt(std::max(0.0, s * s / 4 - det * det));
    const double big = std::sqrt(s / 2 + root), small = std::sqrt(std::max(0.0, s / 2 - root));
    const double ratio = small > 0 ? big / small : 1e9;
    stretch.push_back({ ratio, area });
    density.push_back({ det, area });
    total += area;
    over += ratio > 2 ? area : 0;
  }
  if (total > 0)
  {
    result.AreaStretchedOver2x = over / total;
    result.Stretch95 = Percentile(stretch, 0.95);
    const double low = Percentile(density, 0.05);
    result.DensityRatio = low > 0 ? Percentile(density, 0.95) / low : 1e9;
  }
  return result;
}
} // namespace ra

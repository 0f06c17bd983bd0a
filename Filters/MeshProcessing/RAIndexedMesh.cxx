#include "RAIndexedMesh.h"

#include "vtkCellArray.h"
#include "vtkDoubleArray.h"
#include "vtkIdTypeArray.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <numeric>
#include <sstream>
#include <unordered_map>

namespace ra
{
namespace
{
struct PointHash
{
  size_t operator()(const Vec3& p) const
  {
    const std::hash<double> h;
    return h(p.X) ^ (h(p.Y) * 0x9e3779b97f4a7c15ULL) ^ (h(p.Z) * 0xc2b2ae3d27d4eb4fULL);
  }
};
struct PointEqual
{
  bool operator()(const Vec3& a, const Vec3& b) const
  {
    return a.X == b.X && a.Y == b.Y && a.Z == b.Z;
  }
};

}

std::string ImportTriangleMesh(vtkPolyData* input, bool requireClosed, IndexedMesh& mesh)
{
  mesh = IndexedMesh();
  vtkPoints* points = input ? input->GetPoints() : nullptr;
  vtkCellArray* polys = input ? input->GetPolys() : nullptr;
  if (!points || !polys || polys->GetNumberOfCells() == 0)
  {
    return "the mesh has no triangles";
  }
  if (input->GetNumberOfStrips() > 0)
  {
    return "the mesh has triangle strips; convert them to triangles first (vtkTriangleFilter)";
  }
  // Merge points at identical coordinates: files written as triangle soups (STL) repeat them.
  std::unordered_map<Vec3, int, PointHash, PointEqual> index;
  index.reserve(points->GetNumberOfPoints());
  std::vector<int> remap(points->GetNumberOfPoints(), -1);
  for (vtkIdType i = 0; i < points->GetNumberOfPoints(); ++i)
  {
    double x[3];
    points->GetPoint(i, x);
    if (!std::isfinite(x[0]) || !std::isfinite(x[1]) || !std::isfinite(x[2]))
    {
      std::ostringstream s;
      s << "point " << i << " has a NaN or infinite coordinate";
      return s.str();
    }
  }
  const vtkIdType* ids;
  vtkIdType npts;
  vtkIdType cell = 0;
  auto vertexOf = [&](vtkIdType id)
  {
    if (remap[id] < 0)
    {
      double x[3];
      points->GetPoint(id, x);
      const Vec3 p(x[0], x[1], x[2]);
      auto it = index.emplace(p, static_cast<int>(mesh.Points.size()));
      if (it.second)
      {
        mesh.Points.push_back(p);
      }
      else
      {
        ++mesh.MergedPoints;
      }
      remap[id] = it.first->second;
    }
    return remap[id];
  };
  for (polys->InitTraversal(); polys->GetNextCell(npts, ids); ++cell)
  {
    if (npts != 3)
    {
      std::ostringstream s;
      s << "cell " << cell << " has " << npts
        << " points; the mesh must be triangles (vtkTriangleFilter converts polygons)";
      return s.str();
    }
    const std::array<int, 3> t = { vertexOf(ids[0]), vertexOf(ids[1]), vertexOf(ids[2]) };
    if (t[0] == t[1] || t[1] == t[2] || t[2] == t[0])
    {
      ++mesh.DroppedTriangles;
      continue;
    }
    mesh.Triangles.push_back(t);
  }
  if (mesh.Triangles.size() < 1)
  {
    return "the mesh has no triangles with three distinct corners";
  }

  return CheckTriangleMesh(mesh.Points.size(), mesh.Triangles, requireClosed, &mesh.BoundaryEdges);
}

std::string CheckTriangleMesh(size_t points,
  const std::vector<std::array<int, 3>>& triangles,
  bool requireClosed,
  int* boundaryEdges)
{
  int boundary = 0;
  // Edges: each directed edge once (consistent orientation), each undirected edge at most twice.
  std::unordered_map<uint64_t, int> directed; // directed edge -> triangle
  directed.reserve(triangles.size() * 3);
  for (size_t f = 0; f < triangles.size(); ++f)
  {
    const auto& t = triangles[f];
    for (int k = 0; k < 3; ++k)
    {
      if (!directed.emplace(EdgeKey(t[k], t[(k + 1) % 3]), static_cast<int>(f)).second)
      {
        std::ostringstream s;
        s << "the edge between points " << t[k] << " and " << t[(k + 1) % 3]
          << " is used twice in the same direction (a non-manifold edge or inconsistently "
             "oriented triangles)";
        return s.str();
      }
    }
  }
  // Vertex manifoldness: the triangles around each vertex form one fan. Walk it from one triangle
  // through the opposite directed edges and compare the count with the vertex's degree.
  std::vector<int> degree(points, 0), first(points, -1);
  for (size_t f = 0; f < triangles.size(); ++f)
  {
    for (int v : triangles[f])
    {
      ++degree[v];
      first[v] = static_cast<int>(f);
    }
  }
  for (size_t f = 0; f < triangles.size(); ++f)
  {
    const auto& t = triangles[f];
    for (int k = 0; k < 3; ++k)
    {
      boundary += directed.count(EdgeKey(t[(k + 1) % 3], t[k])) == 0;
    }
  }
  if (boundaryEdges)
  {
    *boundaryEdges = boundary;
  }
  if (requireClosed && boundary > 0)
  {
    std::ostringstream s;
    s << "the mesh is open (" << boundary << " boundary edges); a closed surface is needed";
    return s.str();
  }
  for (size_t v = 0; v < points; ++v)
  {
    if (degree[v] == 0)
    {
      continue;
    }
    // Turn around v: in triangle (v, a, b) the next triangle is the one with directed edge (v, b)
    // reversed... i.e. containing (b, v). Count until back at the start or at a boundary; on a
    // boundary, walk the other way too.
    auto next = [&](int f, bool forward) -> int
    {
      const auto& t = triangles[f];
      const int k = t[0] == static_cast<int>(v) ? 0 : (t[1] == static_cast<int>(v) ? 1 : 2);
      const int other = forward ? t[(k + 2) % 3] : t[(k + 1) % 3];
      auto it = directed.find(
        forward ? EdgeKey(static_cast<int>(v), other) : EdgeKey(other, static_cast<int>(v)));
      return it == directed.end() ? -1 : it->second;
    };
    int count = 1;
    bool closed = false;
    for (int f = next(first[v], true); f >= 0; f = next(f, true))
    {
      if (f == first[v])
      {
        closed = true;
        break;
      }
      if (++count > degree[v])
      {
        break;
      }
    }
    if (!closed)
    {
      for (int f = next(first[v], false); f >= 0 && count <= degree[v]; f = next(f, false))
      {
        ++count;
      }
    }
    if (count != degree[v])
    {
      std::ostringstream s;
      s << "point " << v << " is a non-manifold vertex (" << degree[v]
        << " triangles meet there in more than one fan)";
      return s.str();
    }
  }
  if (boundaryEdges)
  {
    *boundaryEdges = boundary;
  }
  return {};
}

void RefineLongEdges(IndexedMesh& mesh, double maxLength)
{
  auto& P = mesh.Points;
  auto& T = mesh.Triangles;
  std::unordered_map<uint64_t, int> owner; // directed edge -> triangle
  owner.reserve(3 * T.size());
  for (size_t t = 0; t < T.size(); ++t)
  {
    for (int k = 0; k < 3; ++k)
    {
      owner[EdgeKey(T[t][k], T[t][(k + 1) % 3])] = static_cast<int>(t);
    }
  }
  const double max2 = maxLength * maxLength;
  std::vector<int> work(T.size());
  std::iota(work.begin(), work.end(), 0);
  while (!work.empty())
  {
    const int t = work.back();
    work.pop_back();
    // Longest edge of t.
    int k = 0;
    double longest = 0;
    for (int e = 0; e < 3; ++e)
    {
      const double l2 = Norm2(P[T[t][e]] - P[T[t][(e + 1) % 3]]);
      if (l2 > longest)
      {
        longest = l2;
        k = e;
      }
    }
    if (longest <= max2)
    {
      continue;
    }
    const int a = T[t][k], b = T[t][(k + 1) % 3], c = T[t][(k + 2) % 3];
    auto twin = owner.find(EdgeKey(b, a));
    if (twin == owner.end())
    {
      continue; // a boundary: not expected on closed meshes
    }
    const int u = twin->second;
    const auto& tu = T[u];
    const int j = tu[0] == b ? 0 : (tu[1] == b ? 1 : 2);
    const int d = tu[(j + 2) % 3];
    const int m = static_cast<int>(P.size());
    P.push_back((P[a] + P[b]) * 0.5);
    // t = (a, b, c) -> (a, m, c) and (m, b, c); u = (b, a, d) -> (b, m, d) and (m, a, d).
    const int t2 = static_cast<int>(T.size()), u2 = t2 + 1;
    T[t] = { a, m, c };
    T.push_back({ m, b, c });
    T[u] = { b, m, d };
    T.push_back({ m, a, d });
    owner.erase(EdgeKey(a, b));
    owner.erase(EdgeKey(b, a));
    owner[EdgeKey(a, m)] = t;
    owner[EdgeKey(m, c)] = t;
    owner[EdgeKey(c, a)] = t;
    owner[EdgeKey(m, b)] = t2;
    owner[EdgeKey(b, c)] = t2;
    owner[EdgeKey(c, m)] = t2;
    owner[EdgeKey(b, m)] = u;
    owner[EdgeKey(m, d)] = u;
    owner[EdgeKey(d, b)] = u;
    owner[EdgeKey(m, a)] = u2;
    owner[EdgeKey(a, d)] = u2;
    owner[EdgeKey(d, m)] = u2;
    for (int x : { t, t2, u, u2 })
    {
      work.push_back(x);
    }
  }
}

vtkSmartPointer<vtkPolyData> ExportTriangleMesh(const std::vector<Vec3>& points,
  const std::vector<std::array<int, 3>>& triangles)
{
  std::vector<vtkIdType> remap(points.size(), -1);
  vtkNew<vtkPoints> outPoints;
  outPoints->SetDataTypeToDouble();
  vtkNew<vtkIdTypeArray> connectivity;
  connectivity->SetNumberOfValues(static_cast<vtkIdType>(3 * triangles.size()));
  vtkIdType n = 0;
  for (const auto& t : triangles)
  {
    for (int v : t)
    {
      if (remap[v] < 0)
      {
        remap[v] = outPoints->InsertNextPoint(points[v].X, points[v].Y, points[v].Z);
      }
      connectivity->SetValue(n++, remap[v]);
    }
  }
  vtkNew<vtkIdTypeArray> offsets;
  offsets->SetNumberOfValues(static_cast<vtkIdType>(triangles.size() + 1));
  for (vtkIdType i = 0; i <= static_cast<vtkIdType>(triangles.size()); ++i)
  {
    offsets->SetValue(i, 3 * i);
  }
  vtkNew<vtkCellArray> polys;
  polys->SetData(offsets, connectivity);
  auto output = vtkSmartPointer<vtkPolyData>::New();
  output->SetPoints(outPoints);
  output->SetPolys(polys);
  return output;
}
}

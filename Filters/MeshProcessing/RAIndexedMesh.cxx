#include "RAIndexedMesh.h"

#include "vtkCellArray.h"
#include "vtkDoubleArray.h"
#include "vtkIdTypeArray.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <numeric>
#include <sstream>
#include <unordered_map>

namespace ra
{
namespace
{
/// The outgoing directed edges of every vertex, in compressed rows: the edges leaving v are
/// To[Start[v]] ... To[Start[v + 1] - 1], each in triangle Face[...]. A vertex has one outgoing
/// edge per triangle it is a corner of, so its row length is its triangle count. Built by two
/// counting passes, it answers "which triangle has edge (u, v)" by scanning one short row, with
/// none of the hashing an edge map costs on half a million edges.
struct OutgoingEdges
{
  std::vector<int> Start, To, Face;

  OutgoingEdges(size_t points, const std::vector<std::array<int, 3>>& triangles)
    : Start(points + 1, 0)
    , To(3 * triangles.size())
    , Face(3 * triangles.size())
  {
    for (const auto& t : triangles)
    {
      for (int v : t)
      {
        ++Start[v + 1];
      }
    }
    for (size_t v = 0; v < points; ++v)
    {
      Start[v + 1] += Start[v];
    }
    std::vector<int> cursor(Start.begin(), Start.end() - 1);
    for (size_t f = 0; f < triangles.size(); ++f)
    {
      const auto& t = triangles[f];
      for (int k = 0; k < 3; ++k)
      {
        const int slot = cursor[t[k]]++;
        To[slot] = t[(k + 1) % 3];
        Face[slot] = static_cast<int>(f);
      }
    }
  }

  int Degree(int v) const { return Start[v + 1] - Start[v]; }

  /// The triangle with directed edge (u, v), or -1.
  int Find(int u, int v) const
  {
    for (int e = Start[u]; e < Start[u + 1]; ++e)
    {
      if (To[e] == v)
      {
        return Face[e];
      }
    }
    return -1;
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
  // Each point takes the smallest id at its coordinates as its representative, found in an
  // open-addressing hash table of the coordinates (a sort of the points cost three times as much).
  const vtkIdType inputPoints = points->GetNumberOfPoints();
  std::vector<Vec3> xyz(inputPoints);
  for (vtkIdType i = 0; i < inputPoints; ++i)
  {
    double x[3];
    points->GetPoint(i, x);
    if (!std::isfinite(x[0]) || !std::isfinite(x[1]) || !std::isfinite(x[2]))
    {
      std::ostringstream s;
      s << "point " << i << " has a NaN or infinite coordinate";
      return s.str();
    }
    xyz[i] = Vec3(x[0], x[1], x[2]);
  }
  std::vector<int> representative(inputPoints);
  {
    size_t size = 16;
    while (size < 2 * static_cast<size_t>(inputPoints))
    {
      size *= 2;
    }
    std::vector<int> table(size, -1);
    auto bits = [](double v)
    {
      v += 0.0; // -0 and +0 are the same coordinate
      uint64_t b;
      std::memcpy(&b, &v, sizeof b);
      return b;
    };
    for (vtkIdType i = 0; i < inputPoints; ++i)
    {
      const Vec3& p = xyz[i];
      uint64_t h = bits(p.X) * 0x9E3779B97F4A7C15ull;
      h = (h ^ (h >> 29) ^ bits(p.Y)) * 0xBF58476D1CE4E5B9ull;
      h = (h ^ (h >> 31) ^ bits(p.Z)) * 0x94D049BB133111EBull;
      size_t slot = (h ^ (h >> 32)) & (size - 1);
      while (true)
      {
        const int j = table[slot];
        if (j < 0)
        {
          table[slot] = static_cast<int>(i);
          representative[i] = static_cast<int>(i);
          break;
        }
        const Vec3& q = xyz[j];
        if (p.X == q.X && p.Y == q.Y && p.Z == q.Z)
        {
          representative[i] = j;
          break;
        }
        slot = (slot + 1) & (size - 1);
      }
    }
  }
  // Output vertices are numbered in the order the triangles first use them.
  std::vector<int> remap(inputPoints, -1), vertexOfRepresentative(inputPoints, -1);
  // Sized once: growing them would copy and fault in their pages again and again.
  mesh.Points.reserve(inputPoints);
  mesh.Triangles.reserve(polys->GetNumberOfCells());
  const vtkIdType* ids;
  vtkIdType npts;
  vtkIdType cell = 0;
  auto vertexOf = [&](vtkIdType id)
  {
    if (remap[id] < 0)
    {
      int& vertex = vertexOfRepresentative[representative[id]];
      if (vertex < 0)
      {
        vertex = static_cast<int>(mesh.Points.size());
        mesh.Points.push_back(xyz[id]);
      }
      else
      {
        ++mesh.MergedPoints;
      }
      remap[id] = vertex;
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
    for (int k = 0; k < 3; ++k)
    {
      if (ids[k] < 0 || ids[k] >= inputPoints)
      {
        std::ostringstream s;
        s << "cell " << cell << " refers to point " << ids[k] << ", but the mesh has "
          << inputPoints << " points";
        return s.str();
      }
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
  const OutgoingEdges edges(points, triangles);
  // Edges: each directed edge once (consistent orientation), so each undirected edge at most
  // twice. A repeated edge is a neighbour seen twice in its vertex's row.
  std::vector<uint32_t> seenFrom(points, 0);
  for (size_t v = 0; v < points; ++v)
  {
    for (int e = edges.Start[v]; e < edges.Start[v + 1]; ++e)
    {
      const int to = edges.To[e];
      if (seenFrom[to] == v + 1)
      {
        std::ostringstream s;
        s << "the edge between points " << v << " and " << to
          << " is used twice in the same direction (a non-manifold edge or inconsistently "
             "oriented triangles)";
        return s.str();
      }
      seenFrom[to] = static_cast<uint32_t>(v + 1);
    }
  }
  for (size_t u = 0; u < points; ++u)
  {
    for (int e = edges.Start[u]; e < edges.Start[u + 1]; ++e)
    {
      boundary += edges.Find(edges.To[e], static_cast<int>(u)) < 0;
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
  // Vertex manifoldness: the triangles around each vertex form one fan. Walk it from one triangle
  // through the opposite directed edges and compare the count with the vertex's degree.
  for (size_t v = 0; v < points; ++v)
  {
    const int degree = edges.Degree(static_cast<int>(v));
    if (degree == 0)
    {
      continue;
    }
    const int first = edges.Face[edges.Start[v]];
    // Triangle (v, a, b) has edges (b, v) and (v, a): the next one forward is the neighbour
    // across the first, with edge (v, b); backward, across the second, with edge (a, v).
    auto next = [&](int f, bool forward) -> int
    {
      const auto& t = triangles[f];
      const int k = t[0] == static_cast<int>(v) ? 0 : (t[1] == static_cast<int>(v) ? 1 : 2);
      return forward ? edges.Find(static_cast<int>(v), t[(k + 2) % 3])
                     : edges.Find(t[(k + 1) % 3], static_cast<int>(v));
    };
    int count = 1;
    bool closed = false;
    for (int f = next(first, true); f >= 0; f = next(f, true))
    {
      if (f == first)
      {
        closed = true;
        break;
      }
      if (++count > degree)
      {
        break;
      }
    }
    if (!closed)
    {
      for (int f = next(first, false); f >= 0 && count <= degree; f = next(f, false))
      {
        ++count;
      }
    }
    if (count != degree)
    {
      std::ostringstream s;
      s << "point " << v << " is a non-manifold vertex (" << degree
        << " triangles meet there in more than one fan)";
      return s.str();
    }
  }
  return {};
}

namespace
{
/// Union-find over vertices joined by the triangles: the root of each vertex.
std::vector<int> VertexParts(size_t points, const std::vector<std::array<int, 3>>& triangles)
{
  std::vector<int> parent(points);
  std::iota(parent.begin(), parent.end(), 0);
  auto root = [&](int v)
  {
    while (parent[v] != v)
    {
      v = parent[v] = parent[parent[v]];
    }
    return v;
  };
  for (const auto& t : triangles)
  {
    parent[root(t[0])] = root(t[1]);
    parent[root(t[1])] = root(t[2]);
  }
  for (size_t v = 0; v < points; ++v)
  {
    parent[v] = root(static_cast<int>(v));
  }
  return parent;
}
}

std::vector<std::array<int, 3>> EdgeNeighbours(size_t points,
  const std::vector<std::array<int, 3>>& triangles)
{
  const OutgoingEdges edges(points, triangles);
  std::vector<std::array<int, 3>> across(triangles.size());
  for (size_t f = 0; f < triangles.size(); ++f)
  {
    for (int k = 0; k < 3; ++k)
    {
      across[f][k] = edges.Find(triangles[f][(k + 1) % 3], triangles[f][k]);
    }
  }
  return across;
}

std::vector<IndexedMesh> ConnectedParts(const IndexedMesh& mesh)
{
  const std::vector<int> root = VertexParts(mesh.Points.size(), mesh.Triangles);
  std::vector<int> partOfRoot(mesh.Points.size(), -1), local(mesh.Points.size(), -1);
  std::vector<IndexedMesh> parts;
  for (const auto& t : mesh.Triangles)
  {
    int& part = partOfRoot[root[t[0]]];
    if (part < 0)
    {
      part = static_cast<int>(parts.size());
      parts.emplace_back();
    }
    IndexedMesh& m = parts[part];
    std::array<int, 3> f;
    for (int k = 0; k < 3; ++k)
    {
      if (local[t[k]] < 0)
      {
        local[t[k]] = static_cast<int>(m.Points.size());
        m.Points.push_back(mesh.Points[t[k]]);
      }
      f[k] = local[t[k]];
    }
    m.Triangles.push_back(f);
  }
  return parts;
}

Topology ClosedMeshTopology(size_t points, const std::vector<std::array<int, 3>>& triangles)
{
  const std::vector<int> root = VertexParts(points, triangles);
  std::vector<char> used(points, 0);
  for (const auto& t : triangles)
  {
    used[t[0]] = used[t[1]] = used[t[2]] = 1;
  }
  Topology topology;
  long vertices = 0;
  for (size_t v = 0; v < points; ++v)
  {
    if (used[v])
    {
      ++vertices;
      topology.Components += root[v] == static_cast<int>(v);
    }
  }
  // A closed mesh has 3F / 2 edges.
  const long faces = static_cast<long>(triangles.size());
  topology.EulerCharacteristic = vertices - 3 * faces / 2 + faces;
  return topology;
}

void RefineLongEdges(IndexedMesh& mesh, double maxLength)
{
  auto& P = mesh.Points;
  auto& T = mesh.Triangles;
  std::vector<std::array<int, 3>> across = EdgeNeighbours(P.size(), T);
  // Triangle x's edge (p, q) has triangle \a to across it now.
  auto repoint = [&](int x, int p, int q, int to)
  {
    for (int e = 0; x >= 0 && e < 3; ++e)
    {
      if (T[x][e] == p && T[x][(e + 1) % 3] == q)
      {
        across[x][e] = to;
      }
    }
  };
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
    const int u = across[t][k];
    if (longest <= max2 || u < 0)
    {
      continue; // short enough, or a boundary (not expected on closed meshes)
    }
    const int a = T[t][k], b = T[t][(k + 1) % 3], c = T[t][(k + 2) % 3];
    const int j = T[u][0] == b ? 0 : (T[u][1] == b ? 1 : 2);
    const int d = T[u][(j + 2) % 3];
    // Outer neighbours, across (b, c), (c, a) of t and (a, d), (d, b) of u.
    const int tbc = across[t][(k + 1) % 3], tca = across[t][(k + 2) % 3];
    const int uad = across[u][(j + 1) % 3], udb = across[u][(j + 2) % 3];
    const int m = static_cast<int>(P.size());
    P.push_back((P[a] + P[b]) * 0.5);
    // t = (a, b, c) -> (a, m, c) and (m, b, c); u = (b, a, d) -> (b, m, d) and (m, a, d).
    const int t2 = static_cast<int>(T.size()), u2 = t2 + 1;
    T[t] = { a, m, c };
    T.push_back({ m, b, c });
    T[u] = { b, m, d };
    T.push_back({ m, a, d });
    across[t] = { u2, t2, tca };
    across.push_back({ u, tbc, t });
    across[u] = { t2, u2, udb };
    across.push_back({ t, uad, u });
    repoint(tbc, c, b, t2);
    repoint(uad, d, a, u2);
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

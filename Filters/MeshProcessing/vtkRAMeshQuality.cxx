#include "vtkRAMeshQuality.h"

#include "RASelfIntersections.h"

#include "RASurfaceFairing.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkGenericCell.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPThreadLocalObject.h"
#include "vtkSMPTools.h"
#include "vtkStaticCellLocator.h"
#include "vtkUnsignedCharArray.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <unordered_map>
#include <vector>

namespace
{
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<K::Point_3>;

struct DisjointSets
{
  std::vector<vtkIdType> Parent;
  explicit DisjointSets(vtkIdType n)
    : Parent(n)
  {
    std::iota(this->Parent.begin(), this->Parent.end(), 0);
  }
  vtkIdType Find(vtkIdType x)
  {
    while (this->Parent[x] != x)
    {
      x = this->Parent[x] = this->Parent[this->Parent[x]];
    }
    return x;
  }
  void Join(vtkIdType a, vtkIdType b) { this->Parent[this->Find(a)] = this->Find(b); }
};
} // namespace

vtkStandardNewMacro(vtkRAMeshQuality);

vtkRAMeshQuality::vtkRAMeshQuality()
{
  this->SetNumberOfInputPorts(2);
}

int vtkRAMeshQuality::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  if (port == 1)
  {
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

namespace
{
/// Mean and maximum distance from the vertices of \a from to the surface of \a to.
std::pair<double, double> VertexDistances(vtkPolyData* from, vtkPolyData* to)
{
  vtkNew<vtkStaticCellLocator> locator;
  locator->SetDataSet(to);
  locator->BuildLocator();
  // On every core (the locator's generic-cell query is thread-safe once built); summed in
  // vertex order afterwards, so the figures do not depend on the threads.
  std::vector<double> distance(from->GetNumberOfPoints());
  vtkSMPThreadLocalObject<vtkGenericCell> cells;
  vtkSMPTools::For(0,
    from->GetNumberOfPoints(),
    [&](vtkIdType first, vtkIdType last)
    {
      vtkGenericCell* cell = cells.Local();
      for (vtkIdType p = first; p < last; ++p)
      {
        double x[3], closest[3], d2;
        vtkIdType id;
        int sub;
        from->GetPoints()->GetPoint(p, x);
        locator->FindClosestPoint(x, closest, cell, id, sub, d2);
        distance[p] = std::sqrt(d2);
      }
    });
  double sum = 0, worst = 0;
  for (double d : distance)
  {
    sum += d;
    worst = std::max(worst, d);
  }
  return { distance.empty() ? 0.0 : sum / distance.size(), worst };
}

/// A triangle's area, its share of the enclosed volume, its angles and aspect ratio.
struct TriangleShape
{
  double Area = 0, SignedVolume = 0;
  bool Degenerate = false; ///< no area to speak of: angles 0 and 180, aspect ratio unbounded
  double Angles[3] = { 0, 0, 0 };
  double MinimumAngle = 0, MaximumAngle = 180, AspectRatio = VTK_DOUBLE_MAX;
};

TriangleShape MeasureTriangle(double p[3][3])
{
  TriangleShape shape;
  double len[3];
  for (int k = 0; k < 3; ++k)
  {
    len[k] = std::sqrt(vtkMath::Distance2BetweenPoints(p[(k + 1) % 3], p[(k + 2) % 3]));
  }
  double e1[3], e2[3], n[3];
  vtkMath::Subtract(p[1], p[0], e1);
  vtkMath::Subtract(p[2], p[0], e2);
  vtkMath::Cross(e1, e2, n);
  const double area = 0.5 * vtkMath::Norm(n);
  shape.Area = area;
  shape.SignedVolume = vtkMath::Dot(p[0], n) / 6.0;
  if (area <= 1e-14 * (len[0] * len[0] + len[1] * len[1] + len[2] * len[2]))
  {
    shape.Degenerate = true;
    return shape;
  }
  double* angle = shape.Angles;
  for (int k = 0; k < 3; ++k)
  {
    // Angle at vertex k, opposite edge k (law of cosines, clamped).
    const double a = len[(k + 1) % 3], b = len[(k + 2) % 3];
    const double cosA = (a * a + b * b - len[k] * len[k]) / (2 * a * b);
    angle[k] = vtkMath::DegreesFromRadians(std::acos(std::max(-1.0, std::min(1.0, cosA))));
  }
  shape.MinimumAngle = std::min({ angle[0], angle[1], angle[2] });
  shape.MaximumAngle = std::max({ angle[0], angle[1], angle[2] });
  const double longest = std::max({ len[0], len[1], len[2] });
  shape.AspectRatio = longest * (len[0] + len[1] + len[2]) / (4.0 * std::sqrt(3.0) * area);
  return shape;
}

/// How a triangle mesh's edges are used and how its vertices connect.
struct Topology
{
  vtkIdType BoundaryEdges = 0, NonManifoldEdges = 0, InconsistentEdges = 0;
  size_t Edges = 0;
  int Components = 0;
};

/// Each undirected edge should be used exactly twice, once in each direction.
Topology MeasureTopology(const std::vector<std::array<vtkIdType, 3>>& tris,
  const std::vector<char>& used)
{
  Topology t;
  std::unordered_map<uint64_t, std::pair<int, int>> edges; // (forward uses, backward uses)
  edges.reserve(tris.size() * 2);
  DisjointSets components(static_cast<vtkIdType>(used.size()));
  for (const auto& f : tris)
  {
    for (int k = 0; k < 3; ++k)
    {
      const vtkIdType a = f[k], b = f[(k + 1) % 3];
      const uint64_t key =
        a < b ? (static_cast<uint64_t>(a) << 32 | b) : (static_cast<uint64_t>(b) << 32 | a);
      auto& use = edges[key];
      (a < b ? use.first : use.second)++;
      components.Join(a, b);
    }
  }
  for (const auto& kv : edges)
  {
    const int total = kv.second.first + kv.second.second;
    t.BoundaryEdges += total == 1;
    t.NonManifoldEdges += total > 2;
    t.InconsistentEdges += total == 2 && kv.second.first != 1;
  }
  t.Edges = edges.size();
  std::vector<char> root(used.size(), 0);
  for (vtkIdType v = 0; v < static_cast<vtkIdType>(used.size()); ++v)
  {
    if (used[v] && !root[components.Find(v)])
    {
      root[components.Find(v)] = 1;
      ++t.Components;
    }
  }
  return t;
}

/// CGAL's self-intersecting pairs of a closed, oriented mesh (-1 when CGAL cannot take it),
/// and which triangles take part (faces are added in cell order), for callers that repair.
vtkIdType FindSelfIntersections(vtkPoints* points,
  const std::vector<std::array<vtkIdType, 3>>& tris,
  vtkPolyData* output)
{
  Mesh mesh;
  std::vector<Mesh::Vertex_index> vi(points->GetNumberOfPoints());
  for (vtkIdType v = 0; v < points->GetNumberOfPoints(); ++v)
  {
    double x[3];
    points->GetPoint(v, x);
    vi[v] = mesh.add_vertex(K::Point_3(x[0], x[1], x[2]));
  }
  bool valid = true;
  for (const auto& t : tris)
  {
    valid = valid && mesh.add_face(vi[t[0]], vi[t[1]], vi[t[2]]) != Mesh::null_face();
  }
  if (!valid)
  {
    return -1;
  }
  std::vector<std::pair<Mesh::Face_index, Mesh::Face_index>> pairs;
  // On every core where CGAL has TBB: the pairs come in another order, the count and the marks
  // are the same.
  CGAL::Polygon_mesh_processing::self_intersections<CGAL::Parallel_if_available_tag>(
    mesh, std::back_inserter(pairs));
  vtkNew<vtkUnsignedCharArray> intersecting;
  intersecting->SetName("SelfIntersecting");
  intersecting->SetNumberOfTuples(static_cast<vtkIdType>(tris.size()));
  intersecting->FillValue(0);
  for (const auto& pair : pairs)
  {
    intersecting->SetValue(static_cast<vtkIdType>(pair.first.idx()), 1);
    intersecting->SetValue(static_cast<vtkIdType>(pair.second.idx()), 1);
  }
  output->GetCellData()->AddArray(intersecting);
  return static_cast<vtkIdType>(pairs.size());
}

/// The kernel's grid test of the same pairs, with the same marks.
vtkIdType FindSelfIntersectionsOnGrid(vtkPoints* points,
  const std::vector<std::array<vtkIdType, 3>>& tris,
  vtkPolyData* output)
{
  std::vector<std::array<double, 3>> x(points->GetNumberOfPoints());
  for (vtkIdType v = 0; v < points->GetNumberOfPoints(); ++v)
  {
    points->GetPoint(v, x[v].data());
  }
  std::vector<std::array<int, 3>> t(tris.size());
  for (size_t f = 0; f < tris.size(); ++f)
  {
    t[f] = {
      static_cast<int>(tris[f][0]), static_cast<int>(tris[f][1]), static_cast<int>(tris[f][2])
    };
  }
  std::vector<char> marks;
  const std::size_t pairs = ra::FindIntersectingTriangles(x, t, marks);
  vtkNew<vtkUnsignedCharArray> intersecting;
  intersecting->SetName("SelfIntersecting");
  intersecting->SetNumberOfTuples(static_cast<vtkIdType>(tris.size()));
  for (size_t f = 0; f < marks.size(); ++f)
  {
    intersecting->SetValue(static_cast<vtkIdType>(f), marks[f] ? 1 : 0);
  }
  output->GetCellData()->AddArray(intersecting);
  return static_cast<vtkIdType>(pairs);
}
} // namespace

int vtkRAMeshQuality::RequestData(vtkInformation*,
  vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  output->ShallowCopy(input);
  vtkPoints* points = input->GetPoints();
  vtkCellArray* polys = input->GetPolys();
  if (!points || !polys || polys->GetNumberOfCells() == 0)
  {
    vtkErrorMacro("The mesh has no triangles.");
    return 0;
  }
  this->NumberOfTriangles = polys->GetNumberOfCells();
  this->NumberOfVertices = 0;

  vtkNew<vtkDoubleArray> minAngle, maxAngle, aspect;
  minAngle->SetName("MinAngle");
  maxAngle->SetName("MaxAngle");
  aspect->SetName("AspectRatio");
  minAngle->SetNumberOfTuples(this->NumberOfTriangles);
  maxAngle->SetNumberOfTuples(this->NumberOfTriangles);
  aspect->SetNumberOfTuples(this->NumberOfTriangles);

  std::vector<std::array<vtkIdType, 3>> tris;
  tris.reserve(this->NumberOfTriangles);
  std::vector<char> used(points->GetNumberOfPoints(), 0);
  this->MinimumAngle = 180.0;
  this->MaximumAngle = 0.0;
  this->AngleHistogram.assign(18, 0);
  this->DegenerateTriangles = 0;
  this->Volume = 0.0;
  this->Area = 0.0;
  const vtkIdType* ids;
  vtkIdType npts;
  vtkIdType c = 0;
  for (polys->InitTraversal(); polys->GetNextCell(npts, ids); ++c)
  {
    if (npts != 3)
    {
      vtkErrorMacro("Cell " << c << " has " << npts << " points; the mesh must be triangles.");
      return 0;
    }
    tris.push_back({ ids[0], ids[1], ids[2] });
    double p[3][3];
    for (int k = 0; k < 3; ++k)
    {
      points->GetPoint(ids[k], p[k]);
      used[ids[k]] = 1;
    }
    const TriangleShape shape = MeasureTriangle(p);
    this->Area += shape.Area;
    this->Volume += shape.SignedVolume;
    minAngle->SetValue(c, shape.MinimumAngle);
    maxAngle->SetValue(c, shape.MaximumAngle);
    aspect->SetValue(c, shape.AspectRatio);
    if (shape.Degenerate)
    {
      ++this->DegenerateTriangles;
      this->AngleHistogram[0] += 2;
      this->AngleHistogram[17] += 1;
      this->MinimumAngle = 0.0;
      this->MaximumAngle = 180.0;
      continue;
    }
    for (double a : shape.Angles)
    {
      ++this->AngleHistogram[std::min(17, static_cast<int>(a / 10.0))];
    }
    this->MinimumAngle = std::min(this->MinimumAngle, shape.MinimumAngle);
    this->MaximumAngle = std::max(this->MaximumAngle, shape.MaximumAngle);
  }
  this->NumberOfVertices = std::count(used.begin(), used.end(), 1);
  {
    std::vector<ra::Vec3> at(points->GetNumberOfPoints());
    for (vtkIdType v = 0; v < points->GetNumberOfPoints(); ++v)
    {
      double x[3];
      points->GetPoint(v, x);
      at[v] = { x[0], x[1], x[2] };
    }
    std::vector<std::array<int, 3>> corners(tris.size());
    for (size_t t = 0; t < tris.size(); ++t)
    {
      corners[t] = {
        static_cast<int>(tris[t][0]), static_cast<int>(tris[t][1]), static_cast<int>(tris[t][2])
      };
    }
    this->MeanNormalDeviation = ra::MeanNormalDeviation(at, corners);
  }

  const Topology topology = MeasureTopology(tris, used);
  this->BoundaryEdges = topology.BoundaryEdges;
  this->NonManifoldEdges = topology.NonManifoldEdges;
  this->InconsistentEdges = topology.InconsistentEdges;
  this->NumberOfComponents = topology.Components;
  // Euler characteristic of closed orientable surfaces: V - E + F = 2 (C - g).
  const long chi = static_cast<long>(this->NumberOfVertices) - static_cast<long>(topology.Edges) +
    static_cast<long>(tris.size());
  this->Genus = static_cast<int>((2L * this->NumberOfComponents - chi) / 2);

  this->SelfIntersections = -1;
  if (this->ComputeSelfIntersections && this->GetWatertight() && this->GetConsistentlyOriented())
  {
    this->SelfIntersections = this->SelfIntersectionTest == GridTest
      ? FindSelfIntersectionsOnGrid(points, tris, output)
      : FindSelfIntersections(points, tris, output);
  }

  this->MeanDistance = this->HausdorffDistance = -1.0;
  vtkPolyData* reference = vtkPolyData::GetData(inputVector[1]);
  if (reference && reference->GetNumberOfCells() > 0)
  {
    const auto there = VertexDistances(input, reference);
    const auto back = VertexDistances(reference, input);
    this->MeanDistance = 0.5 * (there.first + back.first);
    this->HausdorffDistance = std::max(there.second, back.second);
  }

  output->GetCellData()->AddArray(minAngle);
  output->GetCellData()->AddArray(maxAngle);
  output->GetCellData()->AddArray(aspect);
  auto addField = [&](const char* name, double value)
  {
    vtkNew<vtkDoubleArray> a;
    a->SetName(name);
    a->InsertNextValue(value);
    output->GetFieldData()->AddArray(a);
  };
  vtkNew<vtkIdTypeArray> histogram;
  histogram->SetName("AngleHistogram");
  for (vtkIdType n : this->AngleHistogram)
  {
    histogram->InsertNextValue(n);
  }
  output->GetFieldData()->AddArray(histogram);
  addField("MinimumAngle", this->MinimumAngle);
  addField("MaximumAngle", this->MaximumAngle);
  addField("Watertight", this->GetWatertight());
  addField("ConsistentlyOriented", this->GetConsistentlyOriented());
  addField("SelfIntersections", static_cast<double>(this->SelfIntersections));
  addField("Genus", this->Genus);
  addField("Volume", this->Volume);
  addField("Area", this->Area);
  addField("MeanNormalDeviation", this->MeanNormalDeviation);
  addField("MeanDistance", this->MeanDistance);
  addField("HausdorffDistance", this->HausdorffDistance);
  return 1;
}

void vtkRAMeshQuality::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ComputeSelfIntersections: " << this->ComputeSelfIntersections << "\n";
  os << indent
     << "SelfIntersectionTest: " << (this->SelfIntersectionTest == GridTest ? "Grid" : "CGAL")
     << "\n";
  os << indent << "NumberOfTriangles: " << this->NumberOfTriangles << "\n";
  os << indent << "AngleRange: [" << this->MinimumAngle << ", " << this->MaximumAngle << "]\n";
  os << indent << "BoundaryEdges: " << this->BoundaryEdges << "\n";
  os << indent << "NonManifoldEdges: " << this->NonManifoldEdges << "\n";
  os << indent << "InconsistentEdges: " << this->InconsistentEdges << "\n";
  os << indent << "SelfIntersections: " << this->SelfIntersections << "\n";
  os << indent << "Genus: " << this->Genus << "\n";
  os << indent << "Volume: " << this->Volume << "\n";
}

#include "vtkRAQuadricSimplification.h"

#include "RAIndexedMesh.h"
#include "RAMeshGeometry.h"

#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMath.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"

#include <algorithm>
#include <sstream>
#include <unordered_map>

vtkStandardNewMacro(vtkRAQuadricSimplification);

namespace
{
using ra::Vec3;

/// Symmetric 4x4 quadric [A b; b' c] and the area of the face planes summed into it.
struct Quadric
{
  double A00 = 0, A01 = 0, A02 = 0, A11 = 0, A12 = 0, A22 = 0, B0 = 0, B1 = 0, B2 = 0, C = 0;
  double Weight = 0;

  /// weight * (n.x + d)^2 for the plane through \a p with unit normal \a n.
  static Quadric Plane(const Vec3& n, const Vec3& p, double weight)
  {
    Quadric q;
    const double d = -ra::Dot(n, p);
    q.A00 = weight * n.X * n.X;
    q.A01 = weight * n.X * n.Y;
    q.A02 = weight * n.X * n.Z;
    q.A11 = weight * n.Y * n.Y;
    q.A12 = weight * n.Y * n.Z;
    q.A22 = weight * n.Z * n.Z;
    q.B0 = weight * n.X * d;
    q.B1 = weight * n.Y * d;
    q.B2 = weight * n.Z * d;
    q.C = weight * d * d;
    return q;
  }
  Quadric& operator+=(const Quadric& o)
  {
    A00 += o.A00;
    A01 += o.A01;
    A02 += o.A02;
    A11 += o.A11;
    A12 += o.A12;
    A22 += o.A22;
    B0 += o.B0;
    B1 += o.B1;
    B2 += o.B2;
    C += o.C;
    Weight += o.Weight;
    return *this;
  }
  Quadric operator+(const Quadric& o) const
  {
    Quadric q = *this;
    return q += o;
  }
  double Evaluate(const Vec3& p) const
  {
    const double x = p.X, y = p.Y, z = p.Z;
    return x * (A00 * x + 2 * (A01 * y + A02 * z + B0)) + y * (A11 * y + 2 * (A12 * z + B1)) +
      z * (A22 * z + 2 * B2) + C;
  }
  /// The point minimising the quadric, when A is well conditioned.
  bool Minimum(Vec3& x) const
  {
    const double c00 = A11 * A22 - A12 * A12, c01 = A02 * A12 - A01 * A22,
                 c02 = A01 * A12 - A02 * A11;
    const double det = A00 * c00 + A01 * c01 + A02 * c02;
    const double scale = (A00 + A11 + A22) / 3.0;
    // Near-planar or near-cylindrical neighbourhoods make A (nearly) singular: the minimum is a
    // line or plane, and the caller places the vertex on the edge instead.
    if (!(std::abs(det) > 1e-3 * scale * scale * scale))
    {
      return false;
    }
    const double c11 = A00 * A22 - A02 * A02, c12 = A01 * A02 - A00 * A12,
                 c22 = A00 * A11 - A01 * A01;
    x = Vec3(-(c00 * B0 + c01 * B1 + c02 * B2),
          -(c01 * B0 + c11 * B1 + c12 * B2),
          -(c02 * B0 + c12 * B1 + c22 * B2)) /
      det;
    return true;
  }
};

/// A queued collapse: the edge, its ends' versions when it was costed (a later change to either
/// end makes it stale), and the placement, computed once when queued.
struct Candidate
{
  int A, B;
  uint32_t VersionA, VersionB;
  Vec3 Position;
  double Cost;
};

/// Cheapest-first queue of candidates. The binary heap orders (cost, slot) keys while the
/// candidates stay in a pool whose slots are reused: sifting, a large part of the
/// simplification's time, moves a third of the memory a heap of whole candidates would.
class CandidateQueue
{
public:
  void Reserve(size_t n)
  {
    Heap.reserve(n);
    Pool.reserve(n);
  }
  bool Empty() const { return Heap.empty(); }
  void Push(const Candidate& c)
  {
    uint32_t slot;
    if (Free.empty())
    {
      slot = static_cast<uint32_t>(Pool.size());
      Pool.push_back(c);
    }
    else
    {
      slot = Free.back();
      Free.pop_back();
      Pool[slot] = c;
    }
    Heap.push_back({ c.Cost, slot });
    std::push_heap(Heap.begin(), Heap.end(), Later());
  }
  /// Removes the cheapest candidate and returns it.
  Candidate Pop()
  {
    std::pop_heap(Heap.begin(), Heap.end(), Later());
    const uint32_t slot = Heap.back().Slot;
    Heap.pop_back();
    Free.push_back(slot);
    return Pool[slot];
  }
  /// Makes a heap of everything pushed with PushUnordered (linear time).
  void PushUnordered(const Candidate& c)
  {
    Heap.push_back({ c.Cost, static_cast<uint32_t>(Pool.size()) });
    Pool.push_back(c);
  }
  void Order() { std::make_heap(Heap.begin(), Heap.end(), Later()); }

private:
  struct Key
  {
    double Cost;
    uint32_t Slot;
  };
  // A min-heap on cost alone: equal costs (flat regions have many) come out in the order the
  // heap's own sifting gives them.
  struct Later
  {
    bool operator()(const Key& a, const Key& b) const { return a.Cost > b.Cost; }
  };
  std::vector<Key> Heap;
  std::vector<Candidate> Pool;
  std::vector<uint32_t> Free;
};

enum class Verdict
{
  Done,
  Topology,
  Normals,
  Intersection
};

class Simplifier
{
public:
  std::vector<Vec3> P;
  std::vector<std::array<int, 3>> T;
  std::vector<std::vector<int>> VertexFaces;
  std::vector<Quadric> Q;
  std::vector<uint32_t> Version;
  std::vector<char> FaceDead, VertexDead, OnBoundary;
  ra::TriangleGrid Grid;
  std::vector<ra::Box> Boxes; // of each face, kept current while the grid is used
  bool UseGrid = false;
  double CosMaxTurn = 0.5;
  vtkIdType Faces = 0;

  std::array<Vec3, 3> Corners(int f) const { return { P[T[f][0]], P[T[f][1]], P[T[f][2]] }; }

  void BuildGrid()
  {
    double area = 0;
    for (size_t f = 0; f < T.size(); ++f)
    {
      if (!FaceDead[f])
      {
        const auto c = Corners(static_cast<int>(f));
        area += 0.5 * ra::Norm(ra::AreaVector(c[0], c[1], c[2]));
      }
    }
    // Cells about a mean edge length wide hold two or three triangles each.
    const double edge = std::sqrt(4.0 * area / (std::sqrt(3.0) * std::max<vtkIdType>(Faces, 1)));
    Grid.Reset(edge, static_cast<size_t>(Faces));
    Boxes.resize(T.size());
    for (size_t f = 0; f < T.size(); ++f)
    {
      if (!FaceDead[f])
      {
        Boxes[f] = ra::TriangleBox(Corners(static_cast<int>(f)));
        Grid.Insert(static_cast<int>(f), Boxes[f]);
      }
    }
  }

  /// Where collapsing edge ab puts the vertex, and the quadric error there.
  std::pair<Vec3, double> Placement(int a, int b) const
  {
    const Quadric q = Q[a] + Q[b];
    const Vec3 pa = P[a], pb = P[b], mid = (pa + pb) * 0.5;
    Vec3 x;
    const double length2 = ra::Norm2(pb - pa);
    if (!q.Minimum(x) || ra::Norm2(x - mid) > length2)
    {
      // Minimise along the edge: q(pa + t (pb - pa)) is a quadratic in t.
      const double f0 = q.Evaluate(pa), f1 = q.Evaluate(pb), fm = q.Evaluate(mid);
      const double c2 = 2 * (f0 + f1) - 4 * fm, c1 = 4 * fm - 3 * f0 - f1;
      double t = 0.5;
      if (c2 > 1e-12 * (std::abs(f0) + std::abs(f1) + std::abs(fm) + 1e-300))
      {
        t = std::clamp(-c1 / (2 * c2), 0.0, 1.0);
      }
      x = pa + (pb - pa) * t;
    }
    return { x, std::max(0.0, q.Evaluate(x)) };
  }

  Candidate MakeCandidate(int a, int b) const
  {
    const auto placement = this->Placement(a, b);
    return { a, b, Version[a], Version[b], placement.first, placement.second };
  }

  /// Collapses edge ab into \a p when every rule allows it.
  Verdict Collapse(int a, int b, const Vec3& p)
  {
    // Faces of the edge, and the rest of the two stars.
    int shared[2], nShared = 0;
    Changed.clear();
    for (int f : VertexFaces[a])
    {
      const auto& t = T[f];
      if (t[0] == b || t[1] == b || t[2] == b)
      {
        if (nShared == 2)
        {
          return Verdict::Topology;
        }
        shared[nShared++] = f;
      }
      else
      {
        Changed.push_back(f);
      }
    }
    if (nShared == 0)
    {
      return Verdict::Topology;
    }
    for (int f : VertexFaces[b])
    {
      if (f != shared[0] && (nShared < 2 || f != shared[1]))
      {
        Changed.push_back(f);
      }
    }
    // A collapse of an inner edge between two boundary vertices would pinch the surface; and a
    // closed surface cannot go below a tetrahedron.
    if ((nShared == 2 && OnBoundary[a] && OnBoundary[b]) || Faces - nShared < 4)
    {
      return Verdict::Topology;
    }
    // Link condition: the common neighbours of a and b are exactly the far corners of the edge's
    // faces.
    ++Stamp;
    for (int f : VertexFaces[a])
    {
      for (int v : T[f])
      {
        Mark[v] = Stamp;
      }
    }
    int common = 0;
    const uint32_t seen = ++Stamp;
    for (int f : VertexFaces[b])
    {
      for (int v : T[f])
      {
        if (v != a && v != b && Mark[v] == seen - 1)
        {
          Mark[v] = seen;
          ++common;
        }
      }
    }
    if (common != nShared)
    {
      return Verdict::Topology;
    }

    // Normals: no face of the stars may fold or turn too far.
    NewCorners.clear();
    NewIds.clear();
    for (int f : Changed)
    {
      std::array<int, 3> ids = T[f];
      std::array<Vec3, 3> c = Corners(f);
      const Vec3 before = ra::AreaVector(c[0], c[1], c[2]);
      for (int k = 0; k < 3; ++k)
      {
        if (ids[k] == a || ids[k] == b)
        {
          ids[k] = a;
          c[k] = p;
        }
      }
      const Vec3 after = ra::AreaVector(c[0], c[1], c[2]);
      const double nb = ra::Norm(before), na = ra::Norm(after);
      if (!(na > 1e-12 * (ra::Norm2(c[1] - c[0]) + ra::Norm2(c[2] - c[0]))))
      {
        return Verdict::Normals;
      }
      if (nb > 0 && ra::Dot(before, after) < CosMaxTurn * nb * na)
      {
        return Verdict::Normals;
      }
      NewIds.push_back(ids);
      NewCorners.push_back(c);
    }

    // Intersections: new faces against their neighbours in space and against each other.
    if (UseGrid)
    {
      ++Stamp;
      for (int f : Changed)
      {
        FaceMark[f] = Stamp;
      }
      FaceMark[shared[0]] = Stamp;
      FaceMark[shared[1 % nShared]] = Stamp;
      const uint32_t skip = Stamp;
      // One grid query for the union of the new faces' boxes, then box tests per face.
      std::vector<ra::Box>& boxes = NewBoxes;
      boxes.clear();
      ra::Box all;
      for (const auto& c : NewCorners)
      {
        boxes.push_back(ra::TriangleBox(c));
        all.Add(boxes.back().Min);
        all.Add(boxes.back().Max);
      }
      bool hit = false;
      Grid.Query(all,
        QueryStamp,
        QueryCounter,
        [&](int g)
        {
          if (hit || FaceMark[g] == skip)
          {
            return;
          }
          const ra::Box& gb = Boxes[g];
          if (!all.Overlaps(gb))
          {
            return;
          }
          const auto q = Corners(g);
          for (size_t i = 0; i < NewIds.size() && !hit; ++i)
          {
            hit =
              boxes[i].Overlaps(gb) && ra::TrianglesIntersect(NewIds[i], NewCorners[i], T[g], q);
          }
        });
      for (size_t i = 0; i < NewIds.size() && !hit; ++i)
      {
        for (size_t j = i + 1; j < NewIds.size() && !hit; ++j)
        {
          hit = boxes[i].Overlaps(boxes[j]) &&
            ra::TrianglesIntersect(NewIds[i], NewCorners[i], NewIds[j], NewCorners[j]);
        }
      }
      if (hit)
      {
        return Verdict::Intersection;
      }
    }

    // Apply.
    for (int s = 0; s < nShared; ++s)
    {
      const int f = shared[s];
      if (UseGrid)
      {
        Grid.Remove(f, Boxes[f]);
      }
      FaceDead[f] = 1;
      for (int v : T[f])
      {
        if (v != a && v != b)
        {
          auto& list = VertexFaces[v];
          list.erase(std::find(list.begin(), list.end(), f));
        }
      }
    }
    for (size_t i = 0; i < Changed.size(); ++i)
    {
      if (UseGrid)
      {
        Grid.Remove(Changed[i], Boxes[Changed[i]]);
      }
      T[Changed[i]] = NewIds[i];
    }
    P[a] = p;
    for (size_t i = 0; i < Changed.size(); ++i)
    {
      if (UseGrid)
      {
        Boxes[Changed[i]] = NewBoxes[i];
        Grid.Insert(Changed[i], NewBoxes[i]);
      }
    }
    VertexFaces[a] = Changed;
    VertexFaces[b].clear();
    VertexFaces[b].shrink_to_fit();
    VertexDead[b] = 1;
    OnBoundary[a] = OnBoundary[a] || OnBoundary[b];
    Q[a] += Q[b];
    ++Version[a];
    Faces -= nShared;
    return Verdict::Done;
  }

  /// The distinct neighbours of \a a.
  void Neighbours(int a, std::vector<int>& out)
  {
    out.clear();
    ++Stamp;
    for (int f : VertexFaces[a])
    {
      for (int v : T[f])
      {
        if (v != a && Mark[v] != Stamp)
        {
          Mark[v] = Stamp;
          out.push_back(v);
        }
      }
    }
  }

  void Init(size_t vertices, size_t faces)
  {
    Mark.assign(vertices, 0);
    FaceMark.assign(faces, 0);
    QueryStamp.assign(faces, 0);
  }

private:
  std::vector<int> Changed;
  std::vector<std::array<int, 3>> NewIds;
  std::vector<std::array<Vec3, 3>> NewCorners;
  std::vector<ra::Box> NewBoxes;
  std::vector<uint32_t> Mark, FaceMark, QueryStamp;
  uint32_t Stamp = 0, QueryCounter = 0;
};

} // namespace

int vtkRAQuadricSimplification::RequestData(vtkInformation*,
  vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  this->NumberOfInputFaces = this->NumberOfOutputFaces = 0;
  this->RejectedByTopology = this->RejectedByNormals = this->RejectedByIntersection = 0;
  this->LargestError = 0.0;
  if (this->TargetNumberOfFaces > 0 && this->TargetNumberOfFaces < 4)
  {
    vtkErrorMacro("TargetNumberOfFaces is " << this->TargetNumberOfFaces
                                            << "; a closed surface needs at least 4 triangles.");
    return 0;
  }
  ra::IndexedMesh mesh;
  const std::string problem = ra::ImportTriangleMesh(input, false, mesh);
  if (!problem.empty())
  {
    vtkErrorMacro("Cannot simplify: " << problem << ".");
    return 0;
  }
  if (mesh.MergedPoints > 0 || mesh.DroppedTriangles > 0)
  {
    vtkWarningMacro("Merged " << mesh.MergedPoints << " duplicate points and dropped "
                              << mesh.DroppedTriangles << " triangles with a repeated corner.");
  }
  const vtkIdType inputFaces = static_cast<vtkIdType>(mesh.Triangles.size());
  this->NumberOfInputFaces = inputFaces;
  vtkIdType target = 0;
  if (this->TargetNumberOfFaces > 0)
  {
    target = this->TargetNumberOfFaces;
  }
  if (this->TargetReduction > 0)
  {
    target = std::max(
      target, static_cast<vtkIdType>(std::llround(inputFaces * (1.0 - this->TargetReduction))));
  }
  if (target == 0 && this->MaximumError <= 0)
  {
    vtkWarningMacro("No target (face count, reduction or error) is set: the mesh is copied.");
    target = inputFaces;
  }
  if (target > inputFaces)
  {
    vtkWarningMacro("The target of " << target << " faces is above the input's " << inputFaces
                                     << ": the mesh is copied unchanged.");
  }

  // One pass: collapse cheapest first until the target; returns the warning to give, if any.
  std::vector<ra::Vec3> points;
  std::vector<std::array<int, 3>> kept;
  auto simplify = [&](bool checkIntersections) -> std::string
  {
    Simplifier s;
    s.P = mesh.Points;
    s.T = mesh.Triangles;
    const size_t nv = s.P.size(), nf = s.T.size();
    s.Init(nv, nf);
    s.VertexFaces.assign(nv, {});
    s.Q.assign(nv, Quadric());
    s.Version.assign(nv, 0);
    s.FaceDead.assign(nf, 0);
    s.VertexDead.assign(nv, 0);
    s.OnBoundary.assign(nv, 0);
    s.Faces = inputFaces;
    s.CosMaxTurn = std::cos(vtkMath::RadiansFromDegrees(this->MaximumNormalChange));
    std::vector<Vec3> normals(nf);
    for (size_t f = 0; f < nf; ++f)
    {
      const auto c = s.Corners(static_cast<int>(f));
      const Vec3 n2 = ra::AreaVector(c[0], c[1], c[2]);
      const double area = 0.5 * ra::Norm(n2);
      normals[f] = ra::Normalized(n2);
      Quadric q = Quadric::Plane(normals[f], c[0], area);
      q.Weight = area;
      for (int v : s.T[f])
      {
        s.Q[v] += q;
        s.VertexFaces[v].push_back(static_cast<int>(f));
      }
    }
    // Boundary and feature edges hold their place through planes perpendicular to their faces.
    std::unordered_map<uint64_t, int> directed;
    if (mesh.BoundaryEdges > 0 || this->PreserveFeatures)
    {
      directed.reserve(3 * nf);
      for (size_t f = 0; f < nf; ++f)
      {
        for (int k = 0; k < 3; ++k)
        {
          directed.emplace(ra::EdgeKey(s.T[f][k], s.T[f][(k + 1) % 3]), static_cast<int>(f));
        }
      }
    }
    const double cosFeature = std::cos(vtkMath::RadiansFromDegrees(this->FeatureAngle));
    for (size_t f = 0; f < nf && !directed.empty(); ++f)
    {
      for (int k = 0; k < 3; ++k)
      {
        const int u = s.T[f][k], v = s.T[f][(k + 1) % 3];
        auto twin = directed.find(ra::EdgeKey(v, u));
        const bool boundary = twin == directed.end();
        if (boundary)
        {
          s.OnBoundary[u] = s.OnBoundary[v] = 1;
        }
        const bool hold = boundary ? this->PreserveBoundary
                                   : (this->PreserveFeatures && u < v &&
                                       ra::Dot(normals[f], normals[twin->second]) < cosFeature);
        if (hold)
        {
          const Vec3 e = s.P[v] - s.P[u];
          const Vec3 m = ra::Normalized(ra::Cross(e, normals[f]));
          Quadric q = Quadric::Plane(m, s.P[u], 1e3 * ra::Norm2(e));
          s.Q[u] += q;
          s.Q[v] += q;
        }
      }
    }

    CandidateQueue queue;
    {
      // Each collapse queues a candidate per neighbour: about six per collapse at most.
      queue.Reserve(3 * nf / 2 + 16);
      for (size_t f = 0; f < nf; ++f)
      {
        for (int k = 0; k < 3; ++k)
        {
          const int u = s.T[f][k], v = s.T[f][(k + 1) % 3];
          if (u < v || (s.OnBoundary[u] && s.OnBoundary[v] && !directed.count(ra::EdgeKey(v, u))))
          {
            queue.PushUnordered(s.MakeCandidate(u, v));
          }
        }
      }
      queue.Order();
    }
    s.UseGrid = checkIntersections;
    vtkIdType gridFaces = s.Faces;
    if (s.UseGrid)
    {
      s.BuildGrid();
    }

    std::vector<Candidate> retry;
    std::vector<int> neighbours;
    vtkIdType collapsedSinceRetry = 0;
    const double maxError2 = this->MaximumError * this->MaximumError;
    const vtkIdType toRemove = std::max<vtkIdType>(1, inputFaces - target);
    vtkIdType nextProgress = 0;
    while (s.Faces > target)
    {
      if (queue.Empty())
      {
        if (retry.empty() || collapsedSinceRetry == 0)
        {
          break;
        }
        for (const Candidate& c : retry)
        {
          if (!s.VertexDead[c.A] && !s.VertexDead[c.B])
          {
            queue.Push(s.MakeCandidate(c.A, c.B));
          }
        }
        retry.clear();
        collapsedSinceRetry = 0;
        continue;
      }
      const Candidate c = queue.Pop();
      if (s.VertexDead[c.A] || s.VertexDead[c.B] || s.Version[c.A] != c.VersionA ||
        s.Version[c.B] != c.VersionB)
      {
        continue;
      }
      const double weight = s.Q[c.A].Weight + s.Q[c.B].Weight;
      const double error2 = weight > 0 ? c.Cost / weight : 0.0;
      if (maxError2 > 0 && error2 > maxError2)
      {
        continue;
      }
      switch (s.Collapse(c.A, c.B, c.Position))
      {
        case Verdict::Topology:
          ++this->RejectedByTopology;
          retry.push_back(c);
          continue;
        case Verdict::Normals:
          ++this->RejectedByNormals;
          retry.push_back(c);
          continue;
        case Verdict::Intersection:
          ++this->RejectedByIntersection;
          retry.push_back(c);
          continue;
        case Verdict::Done:
          break;
      }
      ++collapsedSinceRetry;
      this->LargestError = std::max(this->LargestError, std::sqrt(error2));
      s.Neighbours(c.A, neighbours);
      for (int v : neighbours)
      {
        queue.Push(s.MakeCandidate(c.A, v));
      }
      // Triangles grow as the mesh coarsens; a grid rebuilt at each quartering of the face count
      // keeps a few of them per cell.
      if (s.UseGrid && s.Faces * 4 < gridFaces)
      {
        gridFaces = s.Faces;
        s.BuildGrid();
      }
      const vtkIdType done = inputFaces - s.Faces;
      if (done >= nextProgress)
      {
        this->UpdateProgress(std::min(1.0, static_cast<double>(done) / toRemove));
        nextProgress = done + toRemove / 50 + 1;
        if (this->GetAbortExecute())
        {
          break;
        }
      }
    }
    std::ostringstream warning;
    if (s.Faces > target && target < inputFaces &&
      (this->TargetNumberOfFaces > 0 || this->TargetReduction > 0))
    {
      warning << "Stopped at " << s.Faces << " faces, above the target of " << target
              << ": no further collapse keeps the mesh valid"
              << (maxError2 > 0 ? " within MaximumError." : ".");
    }
    kept.clear();
    kept.reserve(static_cast<size_t>(s.Faces));
    for (size_t f = 0; f < nf; ++f)
    {
      if (!s.FaceDead[f])
      {
        kept.push_back(s.T[f]);
      }
    }
    points = std::move(s.P);
    return warning.str();
  };
  // Collapses that make triangles cross are rare on organs, and checking every collapse for
  // them is most of the cost: a first pass goes without, and only if its result intersects
  // itself does the simplification run again with every collapse checked.
  std::string warning = simplify(false);
  if (this->PreventSelfIntersections)
  {
    double edges = 0;
    for (const auto& t : kept)
    {
      edges += ra::Distance(points[t[0]], points[t[1]]);
    }
    if (ra::CountSelfIntersections(points, kept, kept.empty() ? 1.0 : edges / kept.size()) > 0)
    {
      this->RejectedByTopology = this->RejectedByNormals = 0;
      this->LargestError = 0.0;
      warning = simplify(true);
    }
  }
  if (!warning.empty())
  {
    vtkWarningMacro(<< warning);
  }
  output->ShallowCopy(ra::ExportTriangleMesh(points, kept));
  this->NumberOfOutputFaces = static_cast<vtkIdType>(kept.size());
  this->UpdateProgress(1.0);
  return 1;
}

void vtkRAQuadricSimplification::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "TargetNumberOfFaces: " << this->TargetNumberOfFaces << "\n";
  os << indent << "TargetReduction: " << this->TargetReduction << "\n";
  os << indent << "MaximumError: " << this->MaximumError << "\n";
  os << indent << "MaximumNormalChange: " << this->MaximumNormalChange << "\n";
  os << indent << "PreventSelfIntersections: " << this->PreventSelfIntersections << "\n";
  os << indent << "PreserveBoundary: " << this->PreserveBoundary << "\n";
  os << indent << "PreserveFeatures: " << this->PreserveFeatures << "\n";
  os << indent << "FeatureAngle: " << this->FeatureAngle << "\n";
  os << indent << "NumberOfInputFaces: " << this->NumberOfInputFaces << "\n";
  os << indent << "NumberOfOutputFaces: " << this->NumberOfOutputFaces << "\n";
  os << indent << "Rejected (topology, normals, intersection): " << this->RejectedByTopology << ", "
     << this->RejectedByNormals << ", " << this->RejectedByIntersection << "\n";
  os << indent << "LargestError: " << this->LargestError << "\n";
}

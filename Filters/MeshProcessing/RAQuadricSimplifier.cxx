#include "RAQuadricSimplifier.h"

#include "RAMeshGeometry.h"
#include "RAMeshTopology.h"

#include "vtkMath.h"
#include "vtkSMPTools.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numeric>
#include <sstream>
#include <unordered_map>

namespace ra
{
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

/// An edge and the quadric error of collapsing it, costed when either end last changed.
/// Rejected: a rule refused it, and its neighbourhood has not changed since.
struct EdgeCost
{
  double Cost;
  int A, B;
  uint16_t Bucket; ///< CostBucket(Cost)
  bool Rejected;
};

/// The leading 16 bits of the cost as a float (exponent and 7 mantissa bits): costs within 1% of
/// each other share a bucket, and buckets order as the costs do.
uint16_t CostBucket(double cost)
{
  const float f = static_cast<float>(cost);
  uint32_t bits;
  std::memcpy(&bits, &f, sizeof bits);
  return static_cast<uint16_t>(bits >> 16);
}

/// Indices of the cheapest edges, at least \a take of them, cheapest bucket first (a counting
/// sort: linear, where a comparison sort of the edges was a sixth of the simplification's work).
void SelectCheapest(const std::vector<EdgeCost>& edges,
  size_t candidates,
  size_t take,
  std::vector<size_t>& count,
  std::vector<uint32_t>& order)
{
  count.assign(size_t(1) << 16, 0);
  for (size_t i = 0; i < candidates; ++i)
  {
    ++count[edges[i].Bucket];
  }
  size_t total = 0, last = 0;
  for (; last < count.size(); ++last)
  {
    const size_t n = count[last];
    count[last] = total;
    total += n;
    if (total >= take)
    {
      break;
    }
  }
  order.resize(total);
  for (size_t i = 0; i < candidates; ++i)
  {
    if (edges[i].Bucket <= last)
    {
      order[count[edges[i].Bucket]++] = static_cast<uint32_t>(i);
    }
  }
}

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
  std::vector<Vec3> Points;
  std::vector<std::array<int, 3>> Triangles;
  std::vector<Quadric> Quadrics;
  std::vector<char> FaceDead, VertexDead, OnBoundary;
  ra::TriangleGrid Grid;
  std::vector<ra::Box> Boxes; // of each face, kept current while the grid is used
  bool UseGrid = false;
  double CosMaxTurn = 0.5;
  vtkIdType Faces = 0;

  /// Within a pass: the vertices of the stars that collapses changed (Touched), and the
  /// collapses' survivors (Moved) and ends (Locked).
  std::vector<char> Touched, Moved, Locked;
  std::vector<int> TouchedList, MovedList;

  std::array<Vec3, 3> Corners(int f) const
  {
    return { Points[Triangles[f][0]], Points[Triangles[f][1]], Points[Triangles[f][2]] };
  }

  void Init(size_t vertices)
  {
    Mark.assign(vertices, 0);
    Touched.assign(vertices, 0);
    Moved.assign(vertices, 0);
    Locked.assign(vertices, 0);
  }

  /// The faces around each vertex (compressed rows), from the live faces. Rebuilt between passes:
  /// a collapse leaves only its survivor's star stale (it lacks the other end's faces); the
  /// stars around it keep the collapsed faces, which ForEachStarFace skips as dead.
  void BuildStars()
  {
    if (LiveFaces.empty())
    {
      LiveFaces.resize(Triangles.size());
      std::iota(LiveFaces.begin(), LiveFaces.end(), 0);
    }
    LiveFaces.erase(
      std::remove_if(LiveFaces.begin(), LiveFaces.end(), [&](int f) { return FaceDead[f] != 0; }),
      LiveFaces.end());
    const size_t nv = Points.size();
    StarStart.assign(nv + 1, 0);
    for (int f : LiveFaces)
    {
      for (int v : Triangles[f])
      {
        ++StarStart[v + 1];
      }
    }
    for (size_t v = 0; v < nv; ++v)
    {
      StarStart[v + 1] += StarStart[v];
    }
    StarFaces.resize(StarStart[nv]);
    Cursor.assign(StarStart.begin(), StarStart.end() - 1);
    for (int f : LiveFaces)
    {
      for (int v : Triangles[f])
      {
        StarFaces[Cursor[v]++] = f;
      }
    }
  }

  template<typename F>
  void ForEachStarFace(int v, F&& f) const
  {
    for (int i = StarStart[v], end = StarStart[v + 1]; i < end; ++i)
    {
      if (!FaceDead[StarFaces[i]])
      {
        f(StarFaces[i]);
      }
    }
  }

  /// Calls \a f(v) once for each neighbour v of \a a.
  template<typename F>
  void ForEachNeighbour(int a, F&& f)
  {
    const uint32_t stamp = ++Stamp;
    ForEachStarFace(a,
      [&](int face)
      {
        for (int v : Triangles[face])
        {
          if (v != a && Mark[v] != stamp)
          {
            Mark[v] = stamp;
            f(v);
          }
        }
      });
  }

  void BuildGrid()
  {
    // Scratch marks of the intersection tests (only a run with the grid makes them).
    FaceMark.resize(Triangles.size(), 0);
    QueryStamp.resize(Triangles.size(), 0);
    double area = 0;
    for (size_t f = 0; f < Triangles.size(); ++f)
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
    Boxes.resize(Triangles.size());
    for (size_t f = 0; f < Triangles.size(); ++f)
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
    const Quadric q = Quadrics[a] + Quadrics[b];
    const Vec3 pa = Points[a], pb = Points[b], d = pb - pa;
    Vec3 x;
    if (q.Minimum(x) && ra::Norm2(x - (pa + pb) * 0.5) <= ra::Norm2(d))
    {
      return { x, std::max(0.0, q.Evaluate(x)) };
    }
    // Minimise along the edge: q(pa + t d) = f0 + 2 beta t + alpha t^2.
    const Vec3 g(q.A00 * pa.X + q.A01 * pa.Y + q.A02 * pa.Z + q.B0,
      q.A01 * pa.X + q.A11 * pa.Y + q.A12 * pa.Z + q.B1,
      q.A02 * pa.X + q.A12 * pa.Y + q.A22 * pa.Z + q.B2);
    const Vec3 ad(q.A00 * d.X + q.A01 * d.Y + q.A02 * d.Z,
      q.A01 * d.X + q.A11 * d.Y + q.A12 * d.Z,
      q.A02 * d.X + q.A12 * d.Y + q.A22 * d.Z);
    const double f0 = ra::Dot(pa, g + Vec3(q.B0, q.B1, q.B2)) + q.C;
    const double alpha = ra::Dot(d, ad), beta = ra::Dot(g, d);
    const double f1 = f0 + 2 * beta + alpha, fm = f0 + beta + 0.25 * alpha;
    double t = 0.5;
    if (alpha > 1e-12 * (std::abs(f0) + std::abs(f1) + std::abs(fm) + 1e-300))
    {
      t = std::clamp(-beta / alpha, 0.0, 1.0);
    }
    return { pa + d * t, std::max(0.0, f0 + t * (2 * beta + t * alpha)) };
  }

  /// Costs edges[begin, end) on every core: the placements are a fifth of the work, and each
  /// reads only its two ends.
  void Cost(std::vector<EdgeCost>& edges, size_t begin, size_t end) const
  {
    vtkSMPTools::For(static_cast<vtkIdType>(begin),
      static_cast<vtkIdType>(end),
      [&](vtkIdType first, vtkIdType last)
      {
        for (vtkIdType i = first; i < last; ++i)
        {
          EdgeCost& e = edges[i];
          e.Cost = this->Placement(e.A, e.B).second;
          e.Bucket = CostBucket(e.Cost);
        }
      });
  }

  /// Collapses edge ab into \a p when every rule allows it. The two stars' vertices are then marked
  /// Touched (their rejected edges may be tried again) and a and b Locked until the pass ends.
  Verdict Collapse(int a, int b, const Vec3& p)
  {
    // Faces of the edge, and the rest of the two stars.
    int shared[2], nShared = 0;
    Changed.clear();
    bool tooMany = false;
    ForEachStarFace(a,
      [&](int f)
      {
        const auto& t = Triangles[f];
        if (t[0] == b || t[1] == b || t[2] == b)
        {
          tooMany = tooMany || nShared == 2;
          if (!tooMany)
          {
            shared[nShared++] = f;
          }
        }
        else
        {
          Changed.push_back(f);
        }
      });
    // A collapse of an inner edge between two boundary vertices would pinch the surface; and a
    // closed surface cannot go below a tetrahedron.
    if (tooMany || nShared == 0 || (nShared == 2 && OnBoundary[a] && OnBoundary[b]) ||
      Faces - nShared < 4)
    {
      return Verdict::Topology;
    }
    const auto starOf = [this](int v) { return [this, v](auto&& f) { ForEachStarFace(v, f); }; };
    if (!ra::LinkConditionHolds(
          a, b, nShared, starOf(a), starOf(b), [this](int f) { return Triangles[f]; }, Mark, Stamp))
    {
      return Verdict::Topology;
    }
    ForEachStarFace(b,
      [&](int f)
      {
        if (f != shared[0] && (nShared < 2 || f != shared[1]))
        {
          Changed.push_back(f);
        }
      });

    // Normals: no face of the stars may fold or turn too far.
    NewCorners.clear();
    NewIds.clear();
    for (int f : Changed)
    {
      std::array<int, 3> ids = Triangles[f];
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
      const double nb2 = ra::Norm2(before), na2 = ra::Norm2(after);
      if (ra::IsDegenerate(after, c[0], c[1], c[2]))
      {
        return Verdict::Normals;
      }
      if (nb2 > 0 && ra::Dot(before, after) < CosMaxTurn * std::sqrt(nb2 * na2))
      {
        return Verdict::Normals;
      }
      NewIds.push_back(ids);
      NewCorners.push_back(c);
    }

    if (UseGrid && this->IntersectsOthers(shared, nShared))
    {
      return Verdict::Intersection;
    }

    // Apply. The stars' vertices are marked first, while the faces still name them.
    auto touch = [&](int f)
    {
      for (int u : Triangles[f])
      {
        if (!Touched[u])
        {
          Touched[u] = 1;
          TouchedList.push_back(u);
        }
      }
    };
    for (int k = 0; k < nShared; ++k)
    {
      touch(shared[k]);
    }
    for (int f : Changed)
    {
      touch(f);
    }
    Locked[a] = Locked[b] = 1;
    for (int k = 0; k < nShared; ++k)
    {
      const int f = shared[k];
      if (UseGrid)
      {
        Grid.Remove(f, Boxes[f]);
      }
      FaceDead[f] = 1;
    }
    for (size_t i = 0; i < Changed.size(); ++i)
    {
      const int f = Changed[i];
      if (UseGrid)
      {
        Grid.Remove(f, Boxes[f]);
        Boxes[f] = NewBoxes[i];
        Grid.Insert(f, Boxes[f]);
      }
      Triangles[f] = NewIds[i];
    }
    Points[a] = p;
    VertexDead[b] = 1;
    OnBoundary[a] = OnBoundary[a] || OnBoundary[b];
    Quadrics[a] += Quadrics[b];
    if (!Moved[a])
    {
      Moved[a] = 1;
      MovedList.push_back(a);
    }
    Faces -= nShared;
    return Verdict::Done;
  }

  /// Clears the pass's locks and moves.
  void EndPass()
  {
    for (int v : TouchedList)
    {
      Touched[v] = 0;
    }
    for (int v : MovedList)
    {
      Moved[v] = 0;
      Locked[v] = 0;
    }
    TouchedList.clear();
    MovedList.clear();
  }

private:
  /// Whether a new face (NewIds, NewCorners) crosses a face near it in space or another new face.
  bool IntersectsOthers(const int* shared, int nShared)
  {
    const uint32_t skip = ++Stamp;
    for (int f : Changed)
    {
      FaceMark[f] = skip;
    }
    for (int k = 0; k < nShared; ++k)
    {
      FaceMark[shared[k]] = skip;
    }
    // One grid query for the union of the new faces' boxes, then box tests per face.
    NewBoxes.clear();
    ra::Box all;
    for (const auto& c : NewCorners)
    {
      NewBoxes.push_back(ra::TriangleBox(c));
      all.Add(NewBoxes.back().Min);
      all.Add(NewBoxes.back().Max);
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
          hit = NewBoxes[i].Overlaps(gb) &&
            ra::TrianglesIntersect(NewIds[i], NewCorners[i], Triangles[g], q);
        }
      });
    for (size_t i = 0; i < NewIds.size() && !hit; ++i)
    {
      for (size_t j = i + 1; j < NewIds.size() && !hit; ++j)
      {
        hit = NewBoxes[i].Overlaps(NewBoxes[j]) &&
          ra::TrianglesIntersect(NewIds[i], NewCorners[i], NewIds[j], NewCorners[j]);
      }
    }
    return hit;
  }

  std::vector<int> LiveFaces, StarStart, StarFaces, Cursor;
  std::vector<int> Changed;
  std::vector<std::array<int, 3>> NewIds;
  std::vector<std::array<Vec3, 3>> NewCorners;
  std::vector<ra::Box> NewBoxes;
  std::vector<uint32_t> Mark, FaceMark, QueryStamp;
  uint32_t Stamp = 0, QueryCounter = 0;
};

/// The quadric of a face's plane, weighted by its area.
Quadric FacePlane(const Simplifier& s, int f)
{
  const auto c = s.Corners(f);
  const Vec3 n2 = ra::AreaVector(c[0], c[1], c[2]);
  const double area = 0.5 * ra::Norm(n2);
  Quadric q = Quadric::Plane(ra::Normalized(n2), c[0], area);
  q.Weight = area;
  return q;
}

/// Each vertex gathers the planes of its star, on every core (in face order, as a scatter over
/// the faces would add them).
void GatherPlanes(Simplifier& s)
{
  vtkSMPTools::For(0,
    static_cast<vtkIdType>(s.Points.size()),
    [&](vtkIdType first, vtkIdType last)
    {
      for (vtkIdType v = first; v < last; ++v)
      {
        Quadric sum;
        s.ForEachStarFace(static_cast<int>(v), [&](int f) { sum += FacePlane(s, f); });
        s.Quadrics[v] = sum;
      }
    });
}

/// The weight of a held edge's plane per mm^2 of its squared length: far above any face's.
constexpr double HeldEdgeWeight = 1e3;

/// Boundary edges (\\a boundary) and feature edges (\\a features, sharper than \\a cosFeature)
/// hold their place through planes perpendicular to their faces; marks the boundary vertices.
void HoldEdges(Simplifier& s, bool boundary, bool features, double cosFeature)
{
  const size_t nf = s.Triangles.size();
  std::vector<Vec3> normals(nf);
  for (size_t f = 0; f < nf; ++f)
  {
    const auto c = s.Corners(static_cast<int>(f));
    normals[f] = ra::Normalized(ra::AreaVector(c[0], c[1], c[2]));
  }
  std::unordered_map<uint64_t, int> directed;
  directed.reserve(3 * nf);
  for (size_t f = 0; f < nf; ++f)
  {
    for (int k = 0; k < 3; ++k)
    {
      directed.emplace(
        ra::EdgeKey(s.Triangles[f][k], s.Triangles[f][(k + 1) % 3]), static_cast<int>(f));
    }
  }
  for (size_t f = 0; f < nf && !directed.empty(); ++f)
  {
    for (int k = 0; k < 3; ++k)
    {
      const int u = s.Triangles[f][k], v = s.Triangles[f][(k + 1) % 3];
      auto twin = directed.find(ra::EdgeKey(v, u));
      const bool open = twin == directed.end();
      if (open)
      {
        s.OnBoundary[u] = s.OnBoundary[v] = 1;
      }
      const bool hold = open
        ? boundary
        : (features && u < v && ra::Dot(normals[f], normals[twin->second]) < cosFeature);
      if (hold)
      {
        const Vec3 e = s.Points[v] - s.Points[u];
        const Vec3 m = ra::Normalized(ra::Cross(e, normals[f]));
        Quadric q = Quadric::Plane(m, s.Points[u], HeldEdgeWeight * ra::Norm2(e));
        s.Quadrics[u] += q;
        s.Quadrics[v] += q;
      }
    }
  }
}

/// Every edge once, listed from each vertex's neighbours, costed. (Listing them from the faces
/// is faster, but orders equal-cost edges otherwise, which changes the meshes the remeshing is
/// then given.)
std::vector<EdgeCost> ListEdges(Simplifier& s)
{
  std::vector<EdgeCost> edges;
  edges.reserve(3 * s.Triangles.size() / 2 + 16);
  for (size_t u = 0; u < s.Points.size(); ++u)
  {
    s.ForEachNeighbour(static_cast<int>(u),
      [&](int v)
      {
        if (static_cast<int>(u) < v)
        {
          edges.push_back({ 0.0, static_cast<int>(u), v, 0, false });
        }
      });
  }
  s.Cost(edges, 0, edges.size());
  return edges;
}

/// Greedy collapse in passes (see Simplifier). Within a pass only a collapse's survivor has a
/// stale star (it gained the other end's faces) and stale edge costs, so its edges wait for the
/// next pass; every other star, read through the live faces, and every other cost are current.
class CollapsePasses
{
public:
  CollapsePasses(Simplifier& s,
    const SimplifyOptions& options,
    SimplifyReport& report,
    const std::function<bool(double)>& progress)
    : Mesh(s)
    , Options(options)
    , Report(report)
    , Progress(progress)
    , InputFaces(s.Faces)
    , MaxError2(options.MaximumError * options.MaximumError)
  {
  }

  void Run(std::vector<EdgeCost> edges)
  {
    const vtkIdType target = Options.TargetFaces;
    const vtkIdType toRemove = std::max<vtkIdType>(1, InputFaces - target);
    vtkIdType gridFaces = Mesh.Faces;
    bool collapsedSinceRetry = true;
    // Edges [0, candidates) may be taken; those after wait, refused with an unchanged
    // neighbourhood.
    size_t candidates = edges.size();
    while (Mesh.Faces > target)
    {
      if (candidates == 0)
      {
        // Every edge was refused: try them all once more when a collapse anywhere (a moved
        // neighbour in space) may have changed the verdict.
        if (!collapsedSinceRetry || edges.empty())
        {
          break;
        }
        for (EdgeCost& e : edges)
        {
          e.Rejected = false;
        }
        candidates = edges.size();
        collapsedSinceRetry = false;
        continue;
      }
      collapsedSinceRetry = Pass(edges, candidates) > 0 || collapsedSinceRetry;
      candidates = NextPassEdges(edges);
      Mesh.EndPass();
      // Triangles grow as the mesh coarsens; a grid rebuilt at each quartering of the face
      // count keeps a few of them per cell.
      if (Mesh.UseGrid && Mesh.Faces * 4 < gridFaces)
      {
        gridFaces = Mesh.Faces;
        Mesh.BuildGrid();
      }
      if (Progress(std::min(1.0, static_cast<double>(InputFaces - Mesh.Faces) / toRemove)))
      {
        break;
      }
    }
  }

private:
  /// One pass: about two faces go with each collapse, so as many of the cheapest edges are
  /// taken as collapses are still needed. Stars overlap, so a pass takes only part of them and
  /// the next pass goes on. Returns the collapses made.
  vtkIdType Pass(std::vector<EdgeCost>& edges, size_t candidates)
  {
    const vtkIdType target = Options.TargetFaces;
    const size_t take = std::min<size_t>(
      candidates, static_cast<size_t>(std::max<vtkIdType>(1, (Mesh.Faces - target + 1) / 2)));
    SelectCheapest(edges, candidates, take, BucketCount, Order);
    vtkIdType collapsed = 0;
    for (size_t i = 0; i < Order.size() && Mesh.Faces > target; ++i)
    {
      EdgeCost& e = edges[Order[i]];
      if (Mesh.Locked[e.A] || Mesh.Locked[e.B])
      {
        continue;
      }
      const auto placement = Mesh.Placement(e.A, e.B);
      const double weight = Mesh.Quadrics[e.A].Weight + Mesh.Quadrics[e.B].Weight;
      const double error2 = weight > 0 ? placement.second / weight : 0.0;
      if (MaxError2 > 0 && error2 > MaxError2)
      {
        e.Rejected = true;
        continue;
      }
      switch (Mesh.Collapse(e.A, e.B, placement.first))
      {
        case Verdict::Topology:
          ++Report.RejectedByTopology;
          e.Rejected = true;
          continue;
        case Verdict::Normals:
          ++Report.RejectedByNormals;
          e.Rejected = true;
          continue;
        case Verdict::Intersection:
          ++Report.RejectedByIntersection;
          e.Rejected = true;
          continue;
        case Verdict::Done:
          break;
      }
      ++collapsed;
      Report.LargestError = std::max(Report.LargestError, std::sqrt(error2));
    }
    return collapsed;
  }

  /// The next pass's edges: those of the moved vertices are costed afresh, those that lost an
  /// end go, and those next to a collapse may be tried again. Returns how many may be taken.
  size_t NextPassEdges(std::vector<EdgeCost>& edges)
  {
    Mesh.BuildStars();
    Waiting.clear();
    size_t kept = 0;
    for (const EdgeCost& e : edges)
    {
      if (Mesh.VertexDead[e.A] || Mesh.VertexDead[e.B] || Mesh.Moved[e.A] || Mesh.Moved[e.B])
      {
        continue;
      }
      if (e.Rejected && !Mesh.Touched[e.A] && !Mesh.Touched[e.B])
      {
        Waiting.push_back(e);
      }
      else
      {
        edges[kept] = e;
        edges[kept++].Rejected = false;
      }
    }
    edges.resize(kept);
    for (int a : Mesh.MovedList)
    {
      Mesh.ForEachNeighbour(a,
        [&](int v)
        {
          if (!Mesh.Moved[v] || a < v)
          {
            edges.push_back({ 0.0, a, v, 0, false });
          }
        });
    }
    Mesh.Cost(edges, kept, edges.size());
    const size_t candidates = edges.size();
    edges.insert(edges.end(), Waiting.begin(), Waiting.end());
    return candidates;
  }

  Simplifier& Mesh;
  const SimplifyOptions& Options;
  SimplifyReport& Report;
  const std::function<bool(double)>& Progress;
  const vtkIdType InputFaces;
  const double MaxError2;
  std::vector<EdgeCost> Waiting;
  std::vector<size_t> BucketCount;
  std::vector<uint32_t> Order;
};
}

void SimplifyMesh(IndexedMesh mesh,
  const SimplifyOptions& options,
  SimplifyReport& report,
  const std::function<bool(double)>& progress)
{
  report = SimplifyReport();
  Simplifier s;
  const bool holdEdges = mesh.BoundaryEdges > 0 || options.PreserveFeatures;
  s.Points = std::move(mesh.Points);
  s.Triangles = std::move(mesh.Triangles);
  const size_t nv = s.Points.size(), nf = s.Triangles.size();
  s.Init(nv);
  s.Quadrics.assign(nv, Quadric());
  s.FaceDead.assign(nf, 0);
  s.VertexDead.assign(nv, 0);
  s.OnBoundary.assign(nv, 0);
  s.Faces = static_cast<vtkIdType>(nf);
  s.CosMaxTurn = std::cos(vtkMath::RadiansFromDegrees(options.MaximumNormalChange));
  s.BuildStars();
  GatherPlanes(s);
  if (holdEdges)
  {
    HoldEdges(s,
      options.PreserveBoundary,
      options.PreserveFeatures,
      std::cos(vtkMath::RadiansFromDegrees(options.FeatureAngle)));
  }
  std::vector<EdgeCost> edges = ListEdges(s);
  s.UseGrid = options.CheckIntersections;
  if (s.UseGrid)
  {
    s.BuildGrid();
  }
  CollapsePasses(s, options, report, progress).Run(std::move(edges));
  if (s.Faces > options.TargetFaces)
  {
    std::ostringstream shortfall;
    shortfall << "Stopped at " << s.Faces << " faces, above the target of " << options.TargetFaces
              << ": no further collapse keeps the mesh valid"
              << (options.MaximumError * options.MaximumError > 0 ? " within MaximumError." : ".");
    report.Shortfall = shortfall.str();
  }
  report.Triangles.reserve(static_cast<size_t>(s.Faces));
  for (size_t f = 0; f < nf; ++f)
  {
    if (!s.FaceDead[f])
    {
      report.Triangles.push_back(s.Triangles[f]);
    }
  }
  report.Points = std::move(s.Points);
}
}

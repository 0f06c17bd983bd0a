#include "RAOrganContacts.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <set>
#include <unordered_map>
#include <utility>

namespace ra
{
namespace
{
/// Grid cells per mean edge for the signed distance: one edge per cell keeps a query to a few
/// dozen triangles.
constexpr double CellsPerEdge = 1.0;

double MeanEdge(const SurfaceMesh& mesh)
{
  double sum = 0;
  for (const auto& t : mesh.Triangles)
  {
    for (int k = 0; k < 3; ++k)
    {
      sum += Distance(mesh.Points[t[k]], mesh.Points[t[(k + 1) % 3]]);
    }
  }
  return mesh.Triangles.empty() ? 1.0 : sum / (3.0 * mesh.Triangles.size());
}

Box Grown(Box box, double margin)
{
  box.Min -= Vec3(margin, margin, margin);
  box.Max += Vec3(margin, margin, margin);
  return box;
}

/// Enclosed volume (divergence theorem; mm^3).
double Volume(const SurfaceMesh& mesh)
{
  double six = 0;
  for (const auto& t : mesh.Triangles)
  {
    six += Dot(mesh.Points[t[0]], Cross(mesh.Points[t[1]], mesh.Points[t[2]]));
  }
  return std::abs(six) / 6.0;
}

/// Area-weighted vertex normals (unit), for moving a vertex into its own organ.
std::vector<Vec3> VertexNormals(const SurfaceMesh& mesh)
{
  std::vector<Vec3> normals(mesh.Points.size());
  for (const auto& t : mesh.Triangles)
  {
    const Vec3 n = AreaVector(mesh.Points[t[0]], mesh.Points[t[1]], mesh.Points[t[2]]);
    for (int k = 0; k < 3; ++k)
    {
      normals[t[k]] += n;
    }
  }
  for (Vec3& n : normals)
  {
    n = Normalized(n);
  }
  return normals;
}

std::vector<std::vector<int>> Neighbours(const SurfaceMesh& mesh)
{
  std::vector<std::vector<int>> ring(mesh.Points.size());
  for (const auto& t : mesh.Triangles)
  {
    for (int k = 0; k < 3; ++k)
    {
      ring[t[k]].push_back(t[(k + 1) % 3]);
      ring[t[k]].push_back(t[(k + 2) % 3]);
    }
  }
  for (auto& r : ring)
  {
    std::sort(r.begin(), r.end());
    r.erase(std::unique(r.begin(), r.end()), r.end());
  }
  return ring;
}

/// Points in a hash grid, for "is any within r of x" (r up to the cell).
class PointGrid
{
public:
  PointGrid(const std::vector<Vec3>& points, double cell)
    : Points(points)
    , Inverse(1.0 / cell)
  {
    for (size_t i = 0; i < points.size(); ++i)
    {
      this->Cells[this->Key(points[i], 0, 0, 0)].push_back(static_cast<int>(i));
    }
  }
  bool Within(const Vec3& x, double r) const
  {
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx)
        {
          const auto it = this->Cells.find(this->Key(x, dx, dy, dz));
          if (it == this->Cells.end())
          {
            continue;
          }
          for (int i : it->second)
          {
            if (Norm2(this->Points[i] - x) <= r * r)
            {
              return true;
            }
          }
        }
    return false;
  }

private:
  uint64_t Key(const Vec3& x, int dx, int dy, int dz) const
  {
    return CellKey(static_cast<int64_t>(std::floor(x.X * this->Inverse)) + dx,
      static_cast<int64_t>(std::floor(x.Y * this->Inverse)) + dy,
      static_cast<int64_t>(std::floor(x.Z * this->Inverse)) + dz);
  }
  const std::vector<Vec3>& Points;
  double Inverse;
  std::unordered_map<uint64_t, std::vector<int>> Cells;
};

/// The angle bounds, with their cosines for the quick test that settles nearly every triangle.
class AngleBounds
{
public:
  explicit AngleBounds(const SeparationTuning& tuning)
    : Minimum(tuning.MinimumAngle)
    , Maximum(tuning.MaximumAngle)
    , CosMinimum(std::cos(tuning.MinimumAngle / Degrees) - CosineMargin)
    , CosMaximum(std::cos(tuning.MaximumAngle / Degrees) + CosineMargin)
  {
  }

  /// How far triangle abc's angles fall outside the bounds, in degrees (0: within).
  double Excess(const Vec3& a, const Vec3& b, const Vec3& c) const
  {
    if (!OutsideAngles(a, b, c, this->CosMinimum, this->CosMaximum))
    {
      return 0;
    }
    double excess = 0;
    for (double angle : Angles(a, b, c))
    {
      excess += std::max(0.0, this->Minimum - angle * Degrees) +
        std::max(0.0, angle * Degrees - this->Maximum);
    }
    return excess;
  }

private:
  static constexpr double Degrees = 180.0 / 3.14159265358979323846;
  /// The quick test's bounds are narrowed far above rounding, so that what it passes the
  /// arctangents would pass too.
  static constexpr double CosineMargin = 1e-9;
  double Minimum, Maximum, CosMinimum, CosMaximum;
};

/// The triangles round each vertex.
std::vector<std::vector<int>> Fans(const SurfaceMesh& mesh)
{
  std::vector<std::vector<int>> fans(mesh.Points.size());
  for (size_t t = 0; t < mesh.Triangles.size(); ++t)
  {
    for (int v : mesh.Triangles[t])
    {
      fans[v].push_back(static_cast<int>(t));
    }
  }
  return fans;
}

/// Moves vertex v by \a step, or by a half or a quarter of it, where no triangle round it then
/// leaves the angle bounds (or goes further out) or turns over, and \a allowed accepts where it
/// lands; whether it moved.
bool StepWithinAngles(SurfaceMesh& mesh,
  const std::vector<int>& fan,
  int v,
  const Vec3& step,
  const AngleBounds& bounds,
  const std::function<bool(const Vec3&)>& allowed)
{
  auto excess = [&](int t)
  {
    const auto& c = mesh.Triangles[t];
    return bounds.Excess(mesh.Points[c[0]], mesh.Points[c[1]], mesh.Points[c[2]]);
  };
  auto facing = [&](int t)
  {
    const auto& c = mesh.Triangles[t];
    return AreaVector(mesh.Points[c[0]], mesh.Points[c[1]], mesh.Points[c[2]]);
  };
  std::vector<double> before;
  std::vector<Vec3> normal;
  for (int t : fan)
  {
    before.push_back(excess(t));
    normal.push_back(facing(t));
  }
  const Vec3 home = mesh.Points[v];
  for (double fraction : { 1.0, 0.5, 0.25 })
  {
    mesh.Points[v] = home + step * fraction;
    bool kept = allowed(mesh.Points[v]);
    for (size_t k = 0; k < fan.size() && kept; ++k)
    {
      kept = excess(fan[k]) <= before[k] && Dot(facing(fan[k]), normal[k]) > 0;
    }
    if (kept)
    {
      return true;
    }
  }
  mesh.Points[v] = home;
  return false;
}

/// Moves the corners of triangles outside the angle bounds towards the centre of their ring, in
/// their tangent plane, where that shrinks the worst excess round them and turns no triangle
/// over; returns the moves made.
size_t RelaxAngles(SurfaceMesh& mesh,
  const std::vector<std::vector<int>>& rings,
  const SeparationTuning& tuning)
{
  const std::vector<std::vector<int>> fans = Fans(mesh);
  const AngleBounds bounds(tuning);
  auto corners = [&](int t) -> std::array<Vec3, 3>
  {
    const auto& tri = mesh.Triangles[t];
    return { mesh.Points[tri[0]], mesh.Points[tri[1]], mesh.Points[tri[2]] };
  };
  auto worst = [&](int v)
  {
    double excess = 0;
    for (int t : fans[v])
    {
      const auto p = corners(t);
      excess = std::max(excess, bounds.Excess(p[0], p[1], p[2]));
    }
    return excess;
  };
  size_t moves = 0;
  for (int sweep = 0; sweep < tuning.RelaxSweeps; ++sweep)
  {
    std::vector<int> candidates;
    for (size_t t = 0; t < mesh.Triangles.size(); ++t)
    {
      const auto p = corners(static_cast<int>(t));
      if (bounds.Excess(p[0], p[1], p[2]) > 0)
      {
        candidates.insert(candidates.end(), mesh.Triangles[t].begin(), mesh.Triangles[t].end());
      }
    }
    std::sort(candidates.begin(), candidates.end());
    candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
    const std::vector<Vec3> normals = VertexNormals(mesh);
    size_t moved = 0;
    for (int v : candidates)
    {
      const double before = worst(v);
      Vec3 centre;
      for (int u : rings[v])
      {
        centre += mesh.Points[u];
      }
      centre = centre / static_cast<double>(std::max<size_t>(rings[v].size(), 1));
      Vec3 step = centre - mesh.Points[v];
      step -= normals[v] * Dot(step, normals[v]);
      const Vec3 home = mesh.Points[v];
      std::vector<Vec3> facing;
      for (int t : fans[v])
      {
        const auto p = corners(t);
        facing.push_back(AreaVector(p[0], p[1], p[2]));
      }
      bool kept = false;
      for (double fraction : { 1.0, 0.5, 0.25 })
      {
        mesh.Points[v] = home + step * fraction;
        bool upright = true;
        for (size_t k = 0; k < fans[v].size() && upright; ++k)
        {
          const auto p = corners(fans[v][k]);
          upright = Dot(AreaVector(p[0], p[1], p[2]), facing[k]) > 0;
        }
        if (upright && worst(v) < before)
        {
          kept = true;
          break;
        }
      }
      if (!kept)
      {
        mesh.Points[v] = home;
      }
      moved += kept;
    }
    moves += moved;
    if (moved == 0)
    {
      break;
    }
  }
  return moves;
}

double MaxEdge(const SurfaceMesh& mesh)
{
  double longest = 0;
  for (const auto& t : mesh.Triangles)
  {
    for (int k = 0; k < 3; ++k)
    {
      longest = std::max(longest, Distance(mesh.Points[t[k]], mesh.Points[t[(k + 1) % 3]]));
    }
  }
  return longest;
}

/// The vertices of \a a in the box of \a b grown by \a reach: the ones worth asking about b.
std::vector<int> InBox(const SurfaceMesh& a, double reach, const SignedDistance& b)
{
  std::vector<int> in;
  const Box box = Grown(b.Bounds(), reach);
  for (size_t v = 0; v < a.Points.size(); ++v)
  {
    if (BoxDistance2(a.Points[v], box) == 0)
    {
      in.push_back(static_cast<int>(v));
    }
  }
  return in;
}

/// The pairs of triangles, one of \a a and one of \a b, that intersect, among the triangles
/// whose corners are all near the other organ (NearVertices), as (triangle of a, triangle of b).
/// They are tested and ordered as IntersectingPairs would on the two sets of triangles as one
/// mesh (a's first, b's corners numbered after a's), without testing either organ against itself.
std::vector<std::pair<int, int>> CrossingPairs(const SurfaceMesh& a,
  const std::vector<char>& nearA,
  const SurfaceMesh& b,
  const std::vector<char>& nearB)
{
  auto taken = [](const SurfaceMesh& mesh, const std::vector<char>& near)
  {
    std::vector<int> out;
    for (size_t t = 0; t < mesh.Triangles.size(); ++t)
    {
      const auto& tri = mesh.Triangles[t];
      if (near[tri[0]] && near[tri[1]] && near[tri[2]])
      {
        out.push_back(static_cast<int>(t));
      }
    }
    return out;
  };
  const std::vector<int> inA = taken(a, nearA), inB = taken(b, nearB);
  if (inA.empty() || inB.empty())
  {
    return {};
  }
  auto corners = [](const SurfaceMesh& mesh, int t) -> std::array<Vec3, 3>
  {
    const auto& c = mesh.Triangles[t];
    return { mesh.Points[c[0]], mesh.Points[c[1]], mesh.Points[c[2]] };
  };
  const double cell = std::max(MeanEdge(a), MeanEdge(b));
  const int offset = static_cast<int>(a.Points.size());
  TriangleGrid grid;
  grid.Reset(cell, inB.size());
  std::vector<Box> boxB(inB.size());
  std::vector<TrianglePlane> planeB(inB.size());
  for (size_t k = 0; k < inB.size(); ++k)
  {
    const std::array<Vec3, 3> q = corners(b, inB[k]);
    boxB[k] = TriangleBox(q);
    planeB[k] = PlaneOf(q);
    grid.Insert(static_cast<int>(k), boxB[k]);
  }
  std::vector<uint32_t> stamp(inB.size(), 0);
  uint32_t counter = 0;
  std::vector<IntersectingPair> found; // in the one mesh's numbering: a's taken, then b's
  for (size_t i = 0; i < inA.size(); ++i)
  {
    const std::array<Vec3, 3> p = corners(a, inA[i]);
    const Box box = TriangleBox(p);
    const TrianglePlane plane = PlaneOf(p);
    grid.Query(box,
      stamp,
      counter,
      [&](int k)
      {
        const auto& tb = b.Triangles[inB[k]];
        const std::array<int, 3> shifted = { tb[0] + offset, tb[1] + offset, tb[2] + offset };
        if (!box.Overlaps(boxB[k]) ||
          !TrianglesIntersect(
            a.Triangles[inA[i]], p, plane, shifted, corners(b, inB[k]), planeB[k]))
        {
          return;
        }
        found.push_back(
          KeyedPair(static_cast<int>(i), static_cast<int>(inA.size()) + k, box, boxB[k], cell));
      });
  }
  std::sort(found.begin(), found.end());
  std::vector<std::pair<int, int>> crossing;
  crossing.reserve(found.size());
  for (const IntersectingPair& x : found)
  {
    crossing.emplace_back(inA[x.Earlier], inB[x.Later - inA.size()]);
  }
  return crossing;
}

/// The vertices among \a candidates of \a a within \a reach of the surface of \a b (inside it
/// included). A triangle of a can meet b's surface only if all its corners are within its
/// longest edge of it (each point of a triangle is that near each corner), so these vertices
/// bound the crossing test.
std::vector<char> NearVertices(const SurfaceMesh& a,
  double reach,
  const std::vector<int>& candidates,
  const SignedDistance& b)
{
  std::vector<char> near(a.Points.size(), 0);
  for (int v : candidates)
  {
    near[v] = b.MaybeWithin(a.Points[v], reach);
  }
  return near;
}

/// CrossingPairs among the candidate vertices of each organ (SeparateOrgans' margins).
std::vector<std::pair<int, int>> CrossingPairs(const SurfaceMesh& a,
  double longestA,
  const std::vector<int>& candidatesA,
  const SignedDistance& da,
  const SurfaceMesh& b,
  double longestB,
  const std::vector<int>& candidatesB,
  const SignedDistance& db)
{
  const std::vector<char> nearA = NearVertices(a, longestA, candidatesA, db);
  if (std::find(nearA.begin(), nearA.end(), 1) == nearA.end())
  {
    return {};
  }
  return CrossingPairs(a, nearA, b, NearVertices(b, longestB, candidatesB, da));
}

} // namespace

double DistanceCell(const SurfaceMesh& mesh)
{
  return CellsPerEdge * MeanEdge(mesh);
}

ContactMeasure MeasureContact(const SurfaceMesh& a,
  const SignedDistance& da,
  const SurfaceMesh& b,
  const SignedDistance& db)
{
  ContactMeasure m;
  if (!BoxOf(a).Overlaps(BoxOf(b)))
  {
    return m;
  }
  auto inside = [&m](const SurfaceMesh& x, const SignedDistance& distance, std::size_t& count)
  {
    const Box reach = distance.Bounds();
    for (const Vec3& p : x.Points)
    {
      if (BoxDistance2(p, reach) > 0)
      {
        continue;
      }
      const SignedDistance::Result r = distance.Query(p);
      if (r.Distance < 0)
      {
        ++count;
        m.MaximumDepth = std::max(m.MaximumDepth, -r.Distance);
      }
    }
  };
  inside(a, db, m.AInsideB);
  inside(b, da, m.BInsideA);
  const double longestA = MaxEdge(a), longestB = MaxEdge(b);
  m.CrossingPairs =
    CrossingPairs(a, longestA, InBox(a, longestA, db), da, b, longestB, InBox(b, longestB, da), db)
      .size();
  return m;
}

GapMeasure MeasureGap(const SurfaceMesh& a, const SurfaceMesh& b, const std::vector<Vec3>& shared)
{
  GapMeasure g;
  g.Points = shared.size();
  if (shared.empty())
  {
    return g;
  }
  const SignedDistance da(a, CellsPerEdge * MeanEdge(a)), db(b, CellsPerEdge * MeanEdge(b));
  std::vector<double> gaps;
  gaps.reserve(shared.size());
  for (const Vec3& p : shared)
  {
    gaps.push_back(std::max(0.0, da.Query(p).Distance + db.Query(p).Distance));
  }
  std::sort(gaps.begin(), gaps.end());
  for (double x : gaps)
  {
    g.Mean += x / gaps.size();
  }
  g.P95 = gaps[static_cast<size_t>(0.95 * (gaps.size() - 1))];
  g.Maximum = gaps.back();
  return g;
}

namespace
{
/// SeparateOrgans' state: the organs, what is known of each (edge lengths, rings, volume,
/// neighbours, signed distance) and the stages that move them.
class Separation
{
public:
  Separation(std::vector<SurfaceMesh>& organs,
    const std::vector<SharedBoundary>& shared,
    const SeparationTuning& tuning)
    : Organs(organs)
    , Shared(shared)
    , Tuning(tuning)
    , N(organs.size())
    , Cell(N)
    , Longest(N)
    , Rings(N)
    , Volumes(N)
    , Partners(N)
    , Distances(N)
    , Stale(N, 1)
    , RoundStart(N)
    , MovedThisRound(N, 0)
    , Held(N)
  {
    for (size_t i = 0; i < N; ++i)
    {
      Held[i].assign(Organs[i].Points.size(), 0);
      Cell[i] = CellsPerEdge * MeanEdge(Organs[i]);
      Longest[i] = MaxEdge(Organs[i]);
      Rings[i] = Neighbours(Organs[i]);
    }
    for (size_t i = 0; i < N; ++i)
    {
      Volumes[i] = Volume(Organs[i]);
    }
    // Organs whose boxes, grown by the clearance, overlap, or whose labels touch.
    std::set<std::pair<size_t, size_t>> touching;
    for (const SharedBoundary& boundary : Shared)
    {
      if (!boundary.Points.empty())
      {
        touching.insert(std::minmax(boundary.A, boundary.B));
      }
    }
    std::vector<Box> boxes;
    for (const SurfaceMesh& organ : Organs)
    {
      boxes.push_back(BoxOf(organ));
    }
    for (size_t i = 0; i < N; ++i)
    {
      for (size_t j = i + 1; j < N; ++j)
      {
        if (Grown(boxes[i], Tuning.Clearance).Overlaps(boxes[j]) || touching.count({ i, j }))
        {
          Partners[i].push_back(j);
          Partners[j].push_back(i);
        }
      }
    }
  }

  bool Run(const std::function<void(double)>& progress)
  {
    bool separated = PushApart(true);
    if (!Shared.empty())
    {
      CloseGaps();
      separated = PushApart(false);
      for (int round = 0; round < Tuning.BoundaryRounds; ++round)
      {
        if (!ReachSharedBoundary())
        {
          break;
        }
        separated = PushApart(false);
      }
    }
    for (int pass = 0; pass < Tuning.RelaxPasses; ++pass)
    {
      if (progress)
      {
        progress((pass + 1.0) / (Tuning.RelaxPasses + 1.0));
      }
      size_t relaxed = 0;
      for (size_t x = 0; x < N; ++x)
      {
        if (!Partners[x].empty())
        {
          const std::vector<Vec3> before = Organs[x].Points;
          const size_t moves = RelaxAngles(Organs[x], Rings[x], Tuning);
          Stale[x] = Stale[x] || moves > 0;
          relaxed += moves;
          if (moves > 0) // nor is a relaxation worth it
          {
            PutBackCrossings(x, before);
          }
        }
      }
      if (relaxed == 0)
      {
        break;
      }
      separated = PushApart(false);
    }
    return separated;
  }

private:
  /// Where two organs meet, each moves in proportion to its volume: a millimetre costs a large
  /// organ a smaller share of its volume and fidelity than a small one (a vessel on the liver).
  double Share(size_t x, size_t y) const
  {
    const double total = Volumes[x] + Volumes[y];
    return total > 0 ? Volumes[x] / total : 0.5;
  }

  /// A push of vertex v by d moves its neighbours k rings away by d / 2^k (mean of the ring
  /// before), so a contact patch shifts as one piece.
  void Fade(size_t organ, std::vector<Vec3>& push, std::vector<char>& pushed) const
  {
    std::vector<int> front;
    for (size_t v = 0; v < pushed.size(); ++v)
    {
      if (pushed[v])
      {
        front.push_back(static_cast<int>(v));
      }
    }
    for (int ring = 0; ring < Tuning.FadeRings && !front.empty(); ++ring)
    {
      std::unordered_map<int, std::pair<Vec3, int>> next;
      for (int v : front)
      {
        for (int u : Rings[organ][v])
        {
          if (!pushed[u])
          {
            auto& [sum, count] = next[u];
            sum += push[v];
            ++count;
          }
        }
      }
      front.clear();
      for (const auto& [u, sc] : next)
      {
        push[u] = sc.first * (0.5 / sc.second);
        pushed[u] = 1;
        front.push_back(u);
      }
    }
  }

  /// Moves organ \a x by \a push, faded round the pushed vertices.
  void Move(size_t x, std::vector<Vec3>& push, std::vector<char>& pushed)
  {
    Fade(x, push, pushed);
    for (size_t v = 0; v < push.size(); ++v)
    {
      Organs[x].Points[v] += push[v];
    }
    Stale[x] = 1;
  }

  /// Moves organ \a x by \a push, faded round the pushed vertices, vertex by vertex: each by its
  /// move, or a half or a quarter of it, where no triangle round it leaves the angle bounds (or
  /// goes further out) or turns over and \a allowed accepts where it lands.
  void MoveWithinAngles(size_t x,
    std::vector<Vec3>& push,
    std::vector<char>& pushed,
    const std::function<bool(const Vec3&)>& allowed)
  {
    Fade(x, push, pushed);
    const std::vector<std::vector<int>> fans = Fans(Organs[x]);
    const AngleBounds bounds(Tuning);
    for (size_t v = 0; v < push.size(); ++v)
    {
      if (pushed[v])
      {
        StepWithinAngles(Organs[x], fans[v], static_cast<int>(v), push[v], bounds, allowed);
      }
    }
    Stale[x] = 1;
  }

  /// Keeps organ x as the current round of pushes found it, before the round first moves it.
  void KeepRoundStart(size_t x)
  {
    if (!MovedThisRound[x])
    {
      RoundStart[x] = Organs[x].Points;
      MovedThisRound[x] = 1;
    }
  }

  /// Each organ's signed distance, rebuilt only after the organ moved.
  const SignedDistance& DistanceTo(size_t y)
  {
    if (Stale[y])
    {
      Distances[y] = std::make_unique<SignedDistance>(Organs[y], Cell[y]);
      Stale[y] = 0;
    }
    return *Distances[y];
  }

  /// The vertices of x that can meet y during the separation: those within a margin of it at
  /// the start, wider than any distance the separation moves a vertex (an overlap's depth, a
  /// voxel of gap drawn shut, and an edge). Later rounds query only these.
  const std::vector<int>& CandidatesOf(size_t x, size_t y)
  {
    const auto key = std::make_pair(x, y);
    auto it = Candidates.find(key);
    if (it == Candidates.end())
    {
      const SignedDistance& distance = DistanceTo(y);
      const double margin = 2.0 * Tuning.GapReach + 2.0 * Longest[x];
      std::vector<int> near;
      for (size_t v = 0; v < Organs[x].Points.size(); ++v)
      {
        if (distance.MaybeWithin(Organs[x].Points[v], margin))
        {
          near.push_back(static_cast<int>(v));
        }
      }
      it = Candidates.emplace(key, std::move(near)).first;
    }
    return it->second;
  }

  /// Rounds of pushes (and crossing repairs) until nothing moves, or until StallRounds rounds
  /// in a row leave no fewer vertices to push and pairs crossing than the best round did;
  /// \a meeting: the first, where touching organs each go their share. Whether they settled.
  bool PushApart(bool meeting)
  {
    size_t fewest = std::numeric_limits<size_t>::max();
    for (int round = 0, stalled = 0; round < Tuning.MaximumRounds; ++round)
    {
      std::fill(MovedThisRound.begin(), MovedThisRound.end(), 0);
      size_t left = 0; // vertices pushed and pairs crossing this round
      for (size_t x = 0; x < N; ++x)
      {
        for (size_t y : Partners[x])
        {
          // On the first meeting the earlier organ goes its share of the way and the later one
          // the rest, so the two meet between their surfaces, near the labels' shared boundary.
          left += PushOut(x, y, meeting && round == 0 && x < y);
        }
      }
      for (size_t x = 0; x < N; ++x)
      {
        for (size_t y : Partners[x])
        {
          left += y < x ? 0 : StepBackFromCrossings(x, y);
        }
      }
      const bool settled = left == 0;
      // A push is never worth an organ crossing itself: once it does, inside and outside are
      // lost and the pushes that follow go astray.
      for (size_t x = 0; x < N; ++x)
      {
        if (MovedThisRound[x])
        {
          PutBackCrossings(x, RoundStart[x], &Held[x]);
        }
      }
      if (settled)
      {
        return true;
      }
      stalled = left < fewest ? 0 : stalled + 1;
      fewest = std::min(fewest, left);
      if (stalled >= Tuning.StallRounds)
      {
        return false;
      }
    }
    return false;
  }

  /// The vertices of x inside y, or nearer than half the clearance, pushed out to the
  /// clearance (\a first: by x's share of the overlap); how many moved. A vertex of x held
  /// (its organ crossed itself when it moved: a thin part, a rim pushed along itself) stays,
  /// and y's closest triangle gives way round it instead, unless y is held there too.
  size_t PushOut(size_t x, size_t y, bool first)
  {
    const SignedDistance& distance = DistanceTo(y);
    const Box reach = Grown(distance.Bounds(), Tuning.Clearance);
    std::vector<Vec3> push(Organs[x].Points.size());
    std::vector<char> pushed(Organs[x].Points.size(), 0);
    std::vector<Vec3> dent;
    std::vector<char> dented;
    for (int v : CandidatesOf(x, y))
    {
      const Vec3& p = Organs[x].Points[v];
      if (BoxDistance2(p, reach) > 0)
      {
        continue;
      }
      const SignedDistance::Result r = distance.Query(p);
      // Pushed to the clearance, but only once nearer than half of it, so that two organs at
      // the clearance leave each other alone.
      if (!r.Exact || r.Distance >= 0.5 * Tuning.Clearance)
      {
        continue;
      }
      if (!first && GivesWay(x, v, y, r))
      {
        const Vec3 give = r.Outward * (r.Distance - Tuning.Clearance);
        dent.resize(Organs[y].Points.size());
        dented.resize(Organs[y].Points.size(), 0);
        for (int c : Organs[y].Triangles[r.Triangle])
        {
          if (!dented[c] || Norm2(give) > Norm2(dent[c]))
          {
            dent[c] = give;
            dented[c] = 1;
          }
        }
        continue;
      }
      const Vec3 target = first ? p + r.Outward * (Share(x, y) * std::max(0.0, -r.Distance))
                                : r.Closest + r.Outward * Tuning.Clearance;
      push[v] = target - p;
      pushed[v] = 1;
    }
    const size_t count = static_cast<size_t>(std::count(pushed.begin(), pushed.end(), 1));
    const size_t dents = static_cast<size_t>(std::count(dented.begin(), dented.end(), 1));
    if (count > 0)
    {
      KeepRoundStart(x);
      Move(x, push, pushed);
    }
    if (dents > 0)
    {
      KeepRoundStart(y);
      Move(y, dent, dented);
    }
    return count + dents;
  }

  /// Whether organ y gives way to vertex v of x, inside it (\a r: v's query of y): v is held,
  /// and y's closest triangle is not.
  bool GivesWay(size_t x, int v, size_t y, const SignedDistance::Result& r) const
  {
    const auto& corners = Organs[y].Triangles[r.Triangle];
    return Held[x][v] && r.Distance < 0 && !Held[y][corners[0]] && !Held[y][corners[1]] &&
      !Held[y][corners[2]];
  }

  /// Triangles can still cross where neither has a vertex inside the other (an edge through a
  /// triangle): both step into their own organs by the clearance. How many pairs crossed.
  size_t StepBackFromCrossings(size_t x, size_t y)
  {
    const auto crossing = CrossingPairs(Organs[x],
      Longest[x],
      CandidatesOf(x, y),
      DistanceTo(x),
      Organs[y],
      Longest[y],
      CandidatesOf(y, x),
      DistanceTo(y));
    if (crossing.empty())
    {
      return 0;
    }
    for (size_t organ : { x, y })
    {
      KeepRoundStart(organ);
      const std::vector<Vec3> normals = VertexNormals(Organs[organ]);
      std::vector<char> step(Organs[organ].Points.size(), 0);
      for (const auto& [tx, ty] : crossing)
      {
        for (int v : Organs[organ].Triangles[organ == x ? tx : ty])
        {
          step[v] = 1;
        }
      }
      for (size_t v = 0; v < step.size(); ++v)
      {
        if (step[v])
        {
          Organs[organ].Points[v] -= normals[v] * Tuning.Clearance;
        }
      }
      Stale[organ] = 1;
    }
    return crossing.size();
  }

  /// Where the labels touch, the surfaces are drawn together across their gap, each by its
  /// share of what it sees (so a small organ never fills a gap alone): smoothing pulls each
  /// surface off the shared boundary.
  void CloseGaps()
  {
    for (const SharedBoundary& boundary : Shared)
    {
      if (boundary.Points.empty() || boundary.A >= N || boundary.B >= N)
      {
        continue;
      }
      const PointGrid near(boundary.Points, Tuning.GapReach);
      for (const auto& [x, y] :
        { std::pair(boundary.A, boundary.B), std::pair(boundary.B, boundary.A) })
      {
        DrawAcrossGap(x, y, near);
      }
    }
  }

  /// Organ x's vertices near the shared boundary \a near that face y across a gap, drawn
  /// toward it by x's share.
  void DrawAcrossGap(size_t x, size_t y, const PointGrid& near)
  {
    const SignedDistance& distance = DistanceTo(y);
    const std::vector<Vec3> normals = VertexNormals(Organs[x]);
    std::vector<Vec3> push(Organs[x].Points.size());
    std::vector<char> pushed(Organs[x].Points.size(), 0);
    bool any = false;
    for (size_t v = 0; v < Organs[x].Points.size(); ++v)
    {
      const Vec3& p = Organs[x].Points[v];
      if (!near.Within(p, Tuning.GapReach))
      {
        continue;
      }
      const SignedDistance::Result r = distance.Query(p);
      if (!r.Exact || r.Distance <= Tuning.GapLeft || r.Distance > Tuning.GapReach)
      {
        continue;
      }
      // Only a side that faces the other organ is drawn to it (not the far side of a thin
      // organ, which is as near).
      const Vec3 towards = Normalized(r.Closest - p);
      if (Dot(normals[v], towards) < Tuning.GapFacing)
      {
        continue;
      }
      const double along = (r.Distance - Tuning.GapLeft) * Share(x, y);
      push[v] = towards * along;
      pushed[v] = 1;
      any = true;
    }
    if (any)
    {
      // Each vertex takes its share of the draw (faded round the drawn ones) only as far as no
      // triangle round it leaves the angle bounds. A draw that brings a thin organ's sides
      // through each other is not taken: the crack steps that follow close its gaps vertex by
      // vertex, each kept clear of crossings.
      std::vector<Vec3> before = Organs[x].Points;
      MoveWithinAngles(x, push, pushed, [](const Vec3&) { return true; });
      if (!IntersectingPairs(Organs[x].Points, Organs[x].Triangles, Cell[x], nullptr).empty())
      {
        Organs[x].Points = std::move(before);
      }
    }
  }

  /// Where a crack is left across the labels' shared boundary (at a shared point, how far the
  /// two surfaces are apart through it), the surfaces that miss the point move out along their
  /// normals to close it to the boundary's margin, each by its share: the closest triangle's
  /// corners move by their weights, the moves asked of one corner averaged. Whether anything moved.
  bool ReachSharedBoundary()
  {
    std::vector<std::vector<Vec3>> step(N);
    std::vector<std::vector<double>> weight(N);
    for (const SharedBoundary& boundary : Shared)
    {
      if (boundary.Points.empty() || boundary.A >= N || boundary.B >= N)
      {
        continue;
      }
      const size_t ends[2] = { boundary.A, boundary.B };
      for (size_t e : ends)
      {
        step[e].resize(Organs[e].Points.size());
        weight[e].resize(Organs[e].Points.size());
      }
      const SignedDistance* distance[2] = { &DistanceTo(boundary.A), &DistanceTo(boundary.B) };
      for (const Vec3& p : boundary.Points)
      {
        const SignedDistance::Result r[2] = { distance[0]->Query(p, Tuning.GapReach),
          distance[1]->Query(p, Tuning.GapReach) };
        if (!r[0].Exact || !r[1].Exact)
        {
          continue;
        }
        const double crack = r[0].Distance + r[1].Distance;
        if (crack <= Tuning.BoundaryLeft || crack > Tuning.GapReach)
        {
          continue;
        }
        // Neither surface goes past the shared point, into the other's label: one that covers
        // it stays, and one that reaches it leaves the rest of the crack to the other.
        const double need = std::min(crack - Tuning.BoundaryLeft, Tuning.GapLeft);
        const double reach[2] = { std::max(0.0, r[0].Distance), std::max(0.0, r[1].Distance) };
        double along[2];
        along[0] = std::min(reach[0], need * Share(ends[0], ends[1]));
        along[1] = std::min(reach[1], need - along[0]);
        along[0] = std::min(reach[0], need - along[1]);
        for (int k = 0; k < 2; ++k)
        {
          const auto& corners = Organs[ends[k]].Triangles[r[k].Triangle];
          for (int c = 0; c < 3; ++c)
          {
            step[ends[k]][corners[c]] += r[k].Outward * (along[k] * r[k].Weights[c]);
            weight[ends[k]][corners[c]] += r[k].Weights[c];
          }
        }
      }
    }
    bool moved = false;
    for (size_t x = 0; x < N; ++x)
    {
      std::vector<char> stepped(step[x].size(), 0);
      bool any = false;
      for (size_t v = 0; v < step[x].size(); ++v)
      {
        if (weight[x][v] > 0)
        {
          step[x][v] = step[x][v] * (1.0 / weight[x][v]);
          stepped[v] = 1;
          any = true;
        }
      }
      if (!any)
      {
        continue;
      }
      moved = true;
      // Unlike a push out of another organ, closing a crack is worth no triangle's shape, and
      // it stops at the other organ's surface.
      const std::vector<Vec3> home = Organs[x].Points;
      auto outsideOthers = [&](const Vec3& p)
      {
        for (size_t y : Partners[x])
        {
          const SignedDistance& other = DistanceTo(y);
          if (other.MaybeWithin(p, Tuning.Clearance) &&
            other.Query(p, Tuning.Clearance).Distance < Tuning.Clearance)
          {
            return false;
          }
        }
        return true;
      };
      MoveWithinAngles(x, step[x], stepped, outsideOthers);
      PutBackCrossings(x, home);
    }
    return moved;
  }

  /// Organ x's triangles that came to cross each other put back, corners and their ring, to
  /// \a home, until none cross or all that cross are home (a crossing already there at home is
  /// not this step's to mend). The vertices put back are marked in \a held, when given.
  void PutBackCrossings(size_t x, const std::vector<Vec3>& home, std::vector<char>* held = nullptr)
  {
    SurfaceMesh& mesh = Organs[x];
    for (bool moved = true; moved;)
    {
      moved = false;
      auto putBack = [&](int v)
      {
        const Vec3& p = mesh.Points[v];
        const bool away = p.X != home[v].X || p.Y != home[v].Y || p.Z != home[v].Z;
        moved = moved || away;
        if (held && away)
        {
          (*held)[v] = 1;
        }
        Stale[x] = Stale[x] || moved;
        mesh.Points[v] = home[v];
      };
      for (const auto& [f, g] : IntersectingPairs(mesh.Points, mesh.Triangles, Cell[x], nullptr))
      {
        for (int t : { f, g })
        {
          for (int v : mesh.Triangles[t])
          {
            putBack(v);
            for (int u : Rings[x][v])
            {
              putBack(u);
            }
          }
        }
      }
    }
  }

  std::vector<SurfaceMesh>& Organs;
  const std::vector<SharedBoundary>& Shared;
  const SeparationTuning& Tuning;
  const size_t N;
  std::vector<double> Cell, Longest;
  std::vector<std::vector<std::vector<int>>> Rings;
  std::vector<double> Volumes;
  std::vector<std::vector<size_t>> Partners;
  std::vector<std::unique_ptr<SignedDistance>> Distances;
  std::vector<char> Stale;
  /// The organs the current round of pushes moved, each as the round found it.
  std::vector<std::vector<Vec3>> RoundStart;
  std::vector<char> MovedThisRound;
  /// Vertices a round of pushes had to put back (their organ crossed itself there): where one
  /// lies inside another organ, that organ gives way instead.
  std::vector<std::vector<char>> Held;
  std::map<std::pair<size_t, size_t>, std::vector<int>> Candidates;
};
}

bool SeparateOrgans(std::vector<SurfaceMesh>& organs,
  const std::vector<SharedBoundary>& shared,
  const SeparationTuning& tuning,
  const std::function<void(double)>& progress)
{
  return Separation(organs, shared, tuning).Run(progress);
}
}

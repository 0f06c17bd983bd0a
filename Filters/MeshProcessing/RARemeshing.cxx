#include "RARemeshing.h"
#include "RARemeshPart.h"
#include "vtkRAParallel.h"

#include "RAAdvancingFront.h"
#include "RAEditableMesh.h"
#include "RAMeshImprovement.h"
#include "RASizingField.h"
#include "RAVirtualGeometry.h"

#include "vtkMath.h"
#include "vtkSMPTools.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <map>
#include <memory>
#include <numeric>
#include <sstream>

namespace ra
{
namespace
{

/// Remeshed part by part, a part with less area than this many triangles of the asked length
/// would come out as a handful of slivers: it gets the edge length that gives it this many, but
/// no less than this fraction of the asked one (a part of no area would have its edges bisected
/// without end).
constexpr double MinimumPartTriangles = 40, SmallestPartEdgeRatio = 0.1;

/// A part whose fronts fail and whose local remesh keeps bad triangles is tried again at this
/// fraction of its edge length.
constexpr double FinerEdgeRatio = 0.5;

/// Appends a mesh's points and triangles to \a points and \a triangles (its ids shifted).
void AppendMesh(const std::vector<ra::Vec3>& addPoints,
  const std::vector<std::array<int, 3>>& addTriangles,
  std::vector<ra::Vec3>& points,
  std::vector<std::array<int, 3>>& triangles)
{
  const int offset = static_cast<int>(points.size());
  points.insert(points.end(), addPoints.begin(), addPoints.end());
  for (const auto& t : addTriangles)
  {
    triangles.push_back({ t[0] + offset, t[1] + offset, t[2] + offset });
  }
}

/// Which of the combined \a parts (\a partPoints, \a partTriangles) cut through another part.
std::vector<char> PartsThatCross(const std::vector<PartRemesh>& parts,
  const std::vector<ra::Vec3>& partPoints,
  const std::vector<std::array<int, 3>>& partTriangles,
  double h)
{
  std::vector<size_t> firstTriangle;
  size_t triangleCount = 0;
  for (const PartRemesh& r : parts)
  {
    firstTriangle.push_back(triangleCount);
    triangleCount += r.Triangles.size();
  }
  auto partOf = [&](size_t t)
  {
    return static_cast<size_t>(
      std::upper_bound(firstTriangle.begin(), firstTriangle.end(), t) - firstTriangle.begin() - 1);
  };
  std::vector<char> cross(parts.size(), 0);
  for (const auto& pair : ra::IntersectingPairs(partPoints, partTriangles, h, nullptr))
  {
    const size_t a = partOf(pair.first), b = partOf(pair.second);
    cross[a] = cross[a] || a != b;
    cross[b] = cross[b] || a != b;
  }
  return cross;
}

/// Where, in each part offset by MatchVolume, the combination of \a parts (\a partPoints,
/// \a partTriangles) meets another part: its offset corners closer than a twentieth of an edge
/// to another part's triangle, and its triangles that cross another part's (the combination has
/// \a crossings intersecting pairs). Empty for a part that meets none.
std::vector<std::vector<ra::Vec3>> OffsetsThatMeet(const std::vector<PartRemesh>& parts,
  const std::vector<ra::Vec3>& partPoints,
  const std::vector<std::array<int, 3>>& partTriangles,
  double h,
  size_t crossings)
{
  std::vector<size_t> firstTriangle, firstPoint;
  size_t triangleCount = 0, pointCount = 0;
  for (const PartRemesh& r : parts)
  {
    firstTriangle.push_back(triangleCount);
    firstPoint.push_back(pointCount);
    triangleCount += r.Triangles.size();
    pointCount += r.Points.size();
  }
  auto partOf = [](const std::vector<size_t>& first, size_t id)
  {
    return static_cast<size_t>(
      std::upper_bound(first.begin(), first.end(), id) - first.begin() - 1);
  };
  std::vector<std::vector<ra::Vec3>> spots(parts.size());
  auto centroid = [&](int t)
  {
    const auto& f = partTriangles[t];
    return (partPoints[f[0]] + partPoints[f[1]] + partPoints[f[2]]) / 3.0;
  };
  if (crossings > 0)
  {
    for (const auto& pair : ra::IntersectingPairs(partPoints, partTriangles, h, nullptr))
    {
      const size_t a = partOf(firstTriangle, pair.first), b = partOf(firstTriangle, pair.second);
      if (a != b)
      {
        for (const auto& [part, t] :
          { std::make_pair(a, pair.first), std::make_pair(b, pair.second) })
        {
          if (parts[part].Offset)
          {
            spots[part].push_back(centroid(t));
          }
        }
      }
    }
  }
  const double clearance = 0.05 * h;
  ra::TriangleGrid grid;
  grid.Reset(h, partTriangles.size());
  for (size_t t = 0; t < partTriangles.size(); ++t)
  {
    const auto& f = partTriangles[t];
    grid.Insert(static_cast<int>(t),
      ra::TriangleBox({ partPoints[f[0]], partPoints[f[1]], partPoints[f[2]] }));
  }
  // The points of collapsed vertices are still listed, where they were: only corners count.
  std::vector<char> corner(partPoints.size(), 0);
  for (const auto& f : partTriangles)
  {
    corner[f[0]] = corner[f[1]] = corner[f[2]] = 1;
  }
  for (size_t v = 0; v < partPoints.size(); ++v)
  {
    const size_t a = partOf(firstPoint, v);
    if (!corner[v] || !parts[a].Offset)
    {
      continue; // not offset: as near as the remeshing left it
    }
    const ra::Vec3& x = partPoints[v];
    ra::Box box;
    box.Add(x - ra::Vec3{ clearance, clearance, clearance });
    box.Add(x + ra::Vec3{ clearance, clearance, clearance });
    bool meets = false;
    grid.ForEachListed(box,
      [&](int t)
      {
        const size_t b = partOf(firstTriangle, static_cast<size_t>(t));
        const auto& f = partTriangles[t];
        double u, w, z;
        meets = meets ||
          (b != a &&
            ra::ClosestPointOnTriangle(
              x, partPoints[f[0]], partPoints[f[1]], partPoints[f[2]], u, w, z) <
              clearance * clearance);
      });
    if (meets)
    {
      spots[a].push_back(x);
    }
  }
  return spots;
}

/// The centroids of the triangles of \a r outside [minimum, maximum] degrees.
std::vector<ra::Vec3> BadSpots(const PartRemesh& r, double minimum, double maximum)
{
  std::vector<ra::Vec3> spots;
  for (const auto& t : r.Triangles)
  {
    const ra::Vec3 &a = r.Points[t[0]], &b = r.Points[t[1]], &c = r.Points[t[2]];
    const auto angles = ra::Angles(a, b, c);
    const double low = vtkMath::DegreesFromRadians(*std::min_element(angles.begin(), angles.end()));
    const double high =
      vtkMath::DegreesFromRadians(*std::max_element(angles.begin(), angles.end()));
    if (!(low >= minimum && high <= maximum))
    {
      spots.push_back((a + b + c) / 3.0);
    }
  }
  return spots;
}

/// The combined parts \a points and \a triangles after MatchVolume (see RemeshPart): where a
/// part was offset into another part, or within a twentieth of an edge of one (a tetrahedral
/// mesher gives up there), it takes back its points from before the offset around those spots,
/// within one, two, then four edges, and all of them if it still meets one then or if going back
/// round the spots left triangles outside [\a minimum, \a maximum] degrees. (Going back whole
/// parts would lose the volume the offset gave them.) In \a parts and in the combination; \a
/// crossings is the combination's count of intersecting pairs, kept current.
void UndoOffsetsThatMeet(std::vector<PartRemesh>& parts,
  std::vector<ra::Vec3>& partPoints,
  std::vector<std::array<int, 3>>& partTriangles,
  double h,
  double minimum,
  double maximum,
  size_t& crossings)
{
  if (std::none_of(parts.begin(), parts.end(), [](const PartRemesh& r) { return r.Offset; }))
  {
    return;
  }
  auto combine = [&]()
  {
    partPoints.clear();
    partTriangles.clear();
    for (const PartRemesh& r : parts)
    {
      AppendMesh(r.Points, r.Triangles, partPoints, partTriangles);
    }
    crossings = ra::CountSelfIntersections(partPoints, partTriangles, h);
  };
  for (int round = 0; round <= 3; ++round)
  {
    const auto spots = OffsetsThatMeet(parts, partPoints, partTriangles, h, crossings);
    if (std::all_of(spots.begin(), spots.end(), [](const auto& s) { return s.empty(); }))
    {
      return;
    }
    const double radius = (1 << round) * h;
    for (size_t i = 0; i < parts.size(); ++i)
    {
      if (spots[i].empty())
      {
        continue;
      }
      PartRemesh& r = parts[i];
      if (round == 3)
      {
        r.Points = r.OnSurface;
        r.Offset = false;
        continue;
      }
      const size_t badBefore = BadSpots(r, minimum, maximum).size();
      for (size_t v = 0; v < r.Points.size(); ++v)
      {
        for (const ra::Vec3& x : spots[i])
        {
          if (ra::Norm(r.Points[v] - x) < radius)
          {
            r.Points[v] = r.OnSurface[v];
            break;
          }
        }
      }
      if (BadSpots(r, minimum, maximum).size() > badBefore)
      {
        r.Points = r.OnSurface;
        r.Offset = false;
      }
    }
    combine();
  }
}

/// Fronts that completed, with every triangle within the bounds and none cutting another.
bool IsClean(const PartRemesh& r)
{
  return r.Fallback.empty() && r.Result.BadTriangles == 0 && r.Result.Intersections == 0;
}

/// The tries of RemeshPartAsAsked, in order: each runs where the mesh kept so far asks for it
/// (Wanted), with settings of its own (SettingsFor), and its mesh replaces the kept one where
/// it does better (Keeps).
enum class Try
{
  Graded,        ///< graded edges, as asked
  GradedAtSpots, ///< graded again, shorter edges where the graded try left bad or far spots
  Uniform,       ///< uniform edges at the asked length, where the graded ones fell short
  Finer,         ///< uniform at FinerEdgeRatio of the asked length, where the fronts failed
  Shorter,       ///< uniform edges ShorterEdges of the asked length
  Longer,        ///< uniform edges LongerEdges of the asked length
  AtTips,        ///< uniform, shorter edges round the tips and fins the pulls left off
};
/// Fronts that fail at the asked length, with a local remesh that cannot bring every triangle
/// within the bounds, say the part is thinner than its edges: half the length is tried before
/// lengths a few percent off, which move where completed fronts meet but not how thin a part is.
constexpr Try RetryPlan[] = { Try::Graded,
  Try::GradedAtSpots,
  Try::Uniform,
  Try::Finer,
  Try::Shorter,
  Try::Longer,
  Try::AtTips };

/// Where the fronts meet, and so what the repairs are left with, changes from one edge length
/// to the next, and a mesh left with bad triangles at one length is usually clean at another a
/// few percent off.
constexpr double ShorterEdges = 0.97, LongerEdges = 1.03;

/// A mesh beats no mesh (fronts that failed without the local fall-back), then the fewer
/// intersecting, degenerate and bad triangles; ties go to the earlier try.
bool Better(const PartRemesh& a, const PartRemesh& b)
{
  if (a.Triangles.empty() != b.Triangles.empty())
  {
    return !a.Triangles.empty();
  }
  return a.Result < b.Result;
}

/// Whether a retry could replace \a r where it is kept by Better: a mesh with no intersecting,
/// degenerate or bad triangles has none fewer to give, so retrying it is wasted work.
bool CanBeBettered(const PartRemesh& r)
{
  return r.Triangles.empty() || ra::ImprovementResult() < r.Result;
}

/// RemeshPart's tries for one part, after RetryPlan.
class PartRetries
{
public:
  PartRetries(const ra::IndexedMesh& mesh, const PartSettings& settings, bool local, bool retry)
    : Mesh(mesh)
    , Asked(settings)
    , Local(local)
    , Retry(retry)
  {
  }

  PartRemesh Run()
  {
    for (Try kind : RetryPlan)
    {
      if (!Wanted(kind))
      {
        continue;
      }
      if (kind == Try::Shorter)
      {
        Prefetch();
      }
      PartRemesh other = Ahead.count(kind)
        ? std::move(Ahead[kind])
        : RemeshPart(Mesh, SettingsFor(kind), Local && !IsGraded(kind));
      Mark(kind, other);
      if (Keeps(kind, other))
      {
        if (kind == Try::AtTips)
        {
          other.Retried = Best.Retried;
          other.RefinedAtTips = true;
        }
        Best = std::move(other);
      }
    }
    return std::move(Best);
  }

private:
  static bool IsGraded(Try kind) { return kind == Try::Graded || kind == Try::GradedAtSpots; }

  /// The retries at shorter and longer edges do not depend on each other's meshes, only on the
  /// asked length: they run side by side, on every core, and each is then taken in the plan's
  /// order as if it had just run, so the mesh kept is the same. (Fronts that failed make neither
  /// clean, so both are nearly always asked for; the finer retry, rarely asked for and four
  /// times the work, is not run ahead.)
  void Prefetch()
  {
    const std::vector<Try> kinds = { Try::Shorter, Try::Longer };
    std::vector<PartRemesh> meshes(kinds.size());
    vtkSMPTools::For(0,
      static_cast<vtkIdType>(kinds.size()),
      1,
      [&](vtkIdType begin, vtkIdType end)
      {
        for (vtkIdType k = begin; k < end; ++k)
        {
          meshes[k] = RemeshPart(Mesh, SettingsFor(kinds[k]), Local);
        }
      });
    for (size_t k = 0; k < kinds.size(); ++k)
    {
      Ahead[kinds[k]] = std::move(meshes[k]);
    }
  }

  /// Whether \a kind is tried, given the mesh kept so far.
  bool Wanted(Try kind) const
  {
    switch (kind)
    {
      case Try::Graded:
        return Asked.Graded;
      case Try::GradedAtSpots:
        return Asked.Graded && !Best.Triangles.empty() && (!IsClean(Best) || !Best.Far.empty());
      case Try::Uniform:
        // Graded edges are kept where they come out clean (or cannot be bettered).
        return !Asked.Graded || (!IsClean(Best) && CanBeBettered(Best));
      case Try::Shorter:
      case Try::Longer:
        // Without the local fall-back, fronts that fail at the asked length hand the surface to
        // the part-by-part remeshing, which tries again part by part.
        return Retry && !IsClean(Best) && CanBeBettered(Best) &&
          !(!Local && Best.Triangles.empty());
      case Try::AtTips:
        // Only where the fronts completed: a part they fail on would fall back again.
        return Retry && !Asked.Graded && IsClean(Best) && Best.FrontCompleted &&
          !Best.FarOff.empty();
      case Try::Finer:
        // A fall-back already within the bounds cannot be beaten.
        return Retry && Best.Result.BadTriangles > 0 && !Best.FrontCompleted;
    }
    return false;
  }

  PartSettings SettingsFor(Try kind) const
  {
    PartSettings s = Asked;
    if (kind == Try::GradedAtSpots)
    {
      s.RefineSpots = BadSpots(Best, Asked.MinimumAngle, Asked.MaximumAngle);
      s.RefineSpots.insert(s.RefineSpots.end(), Best.Far.begin(), Best.Far.end());
    }
    if (IsGraded(kind))
    {
      return s;
    }
    s.Graded = false;
    switch (kind)
    {
      case Try::Shorter:
        s.EdgeLength = ShorterEdges * Asked.EdgeLength;
        break;
      case Try::Longer:
        s.EdgeLength = LongerEdges * Asked.EdgeLength;
        break;
      case Try::AtTips:
        s.EdgeLength = Best.EdgeLength;
        s.RefineSpots = Best.FarOff;
        break;
      case Try::Finer:
        s.EdgeLength = FinerEdgeRatio * Asked.EdgeLength;
        break;
      default: // the asked length
        break;
    }
    return s;
  }

  /// What the part's report says of a mesh from \a kind.
  void Mark(Try kind, PartRemesh& r) const
  {
    const bool uniformEdges = kind == Try::Uniform || kind == Try::Shorter || kind == Try::Longer;
    if (uniformEdges || kind == Try::Finer)
    {
      r.GaveUpGrading = Asked.Graded;
    }
    r.Retried = kind == Try::Shorter || kind == Try::Longer;
    r.Finer = kind == Try::Finer;
  }

  /// Whether the mesh \a other from \a kind replaces the one kept so far.
  bool Keeps(Try kind, const PartRemesh& other) const
  {
    switch (kind)
    {
      case Try::Graded:
        return true;
      case Try::GradedAtSpots:
        return IsClean(other) && (!IsClean(Best) || other.Far.size() < Best.Far.size());
      case Try::Uniform:
        return !Asked.Graded || Better(other, Best);
      case Try::AtTips:
        return IsClean(other) && other.Farthest < Best.Farthest;
      default:
        return Better(other, Best);
    }
  }

  const ra::IndexedMesh& Mesh;
  const PartSettings& Asked;
  const bool Local, Retry;
  PartRemesh Best;
  std::map<Try, PartRemesh> Ahead; ///< retries run ahead of their turn (Prefetch)
};

/// RemeshPart, tried again where it falls short (RetryPlan). Graded edges (when asked) are kept
/// where they do as well as uniform ones: a part whose graded fronts fail, or whose graded mesh
/// keeps triangles outside the bounds, is remeshed with uniform edges too (graded fronts can
/// close over a knife-edge rim into non-manifold vertices where uniform ones close clean). A
/// part still not clean is remeshed at slightly shorter and then longer edges; the first clean
/// mesh is kept, or else the best; a mesh with nothing left to mend is not tried again. Without \a
/// retry, no tries at other edge lengths (a surface of several parts is then tried again part by
/// part, so that one part's bad triangles do not send every part round again).
PartRemesh RemeshPartAsAsked(const ra::IndexedMesh& mesh,
  const PartSettings& settings,
  bool local,
  bool retry)
{
  return PartRetries(mesh, settings, local, retry).Run();
}

/// Remeshes the parts of a surface together (\a several: part by part where that does better).
class SurfaceRemesh
{
public:
  SurfaceRemesh(const ra::RemeshSettings& asked, const std::function<void(double)>& progress)
    : Settings(asked)
    , Progress(progress)
  {
  }

  /// The parts of \a mesh with area enough to remesh, and the mesh of those; false when none has.
  bool TakeParts(ra::IndexedMesh& mesh, ra::RemeshReport& report)
  {
    const double h = Settings.EdgeLength;
    // A part with less area than one triangle of the smallest part edge length is below what
    // any remesh can resolve, and one of no area (flattened onto a line) would hang the
    // improvement's searches: such parts are left out, and said so.
    const double speckArea = SmallestPartEdgeRatio * SmallestPartEdgeRatio * TriangleArea();
    report.SpeckArea = speckArea;
    report.SpeckEdge = SmallestPartEdgeRatio * h;
    for (ra::IndexedMesh& p : ra::ConnectedParts(mesh))
    {
      const double a = SurfaceArea(p.Points, p.Triangles);
      if (a < speckArea)
      {
        ++report.Specks;
        continue;
      }
      Parts.push_back(std::move(p));
      PartArea.push_back(a);
    }
    report.SurfaceParts = Parts.size();
    if (report.Specks > 0)
    {
      if (Parts.empty())
      {
        return false;
      }
      mesh = ra::IndexedMesh();
      for (const ra::IndexedMesh& p : Parts)
      {
        AppendMesh(p.Points, p.Triangles, mesh.Points, mesh.Triangles);
      }
    }
    return true;
  }

  /// Fronts over the whole surface first. Where they fail (a tunnel a front would close, a
  /// fold it cannot mend) and the surface has several parts, the parts are remeshed one by
  /// one: a part the fronts fail on falls back to local operations alone, the others keep
  /// their front mesh.
  void Run(const ra::IndexedMesh& mesh)
  {
    const bool several = Parts.size() > 1;
    // A part smaller than MinimumPartTriangles of the asked length gets a length of its own
    // (see ByPart), so a surface with one goes part by part from the start.
    const bool smallParts = several &&
      std::any_of(PartArea.begin(),
        PartArea.end(),
        [&](double a) { return a < MinimumPartTriangles * TriangleArea(); });
    if (!smallParts)
    {
      Remeshed = { RemeshPartAsAsked(mesh, Settings, !several, !several) };
      Points = Remeshed[0].Points;
      Triangles = Remeshed[0].Triangles;
    }
    Progress(0.4);
    if (several && (smallParts || !IsClean(Remeshed[0])))
    {
      ByPart(mesh);
    }
  }

  /// The report of the mesh kept, summed over its parts.
  void Report(ra::RemeshReport& report)
  {
    report.FrontCompleted = true;
    report.Parts = Remeshed.size();
    for (const PartRemesh& r : Remeshed)
    {
      report.FrontCompleted = report.FrontCompleted && r.FrontCompleted;
      report.FrontTriangles += r.FrontTriangles;
      report.FrontCrossings += r.FrontCrossings;
      report.Attempts = std::max(report.Attempts, r.Attempts);
      report.BadTriangles += r.Result.BadTriangles;
      report.Intersections += r.Result.Intersections;
      report.UniformParts += r.GaveUpGrading ? 1 : 0;
      report.RetriedParts += r.Retried ? 1 : 0;
      report.TipRefinedParts += r.RefinedAtTips ? 1 : 0;
      report.FinerParts += r.Finer ? 1 : 0;
      if (!r.Fallback.empty())
      {
        report.FirstFallback = report.Fallbacks == 0 ? r.Fallback : report.FirstFallback;
        ++report.Fallbacks;
      }
    }
    report.Points = std::move(Points);
    report.Triangles = std::move(Triangles);
  }

private:
  double TriangleArea() const
  {
    return std::sqrt(3.0) / 4.0 * Settings.EdgeLength * Settings.EdgeLength;
  }

  /// The parts one by one, kept when together they cross nowhere and do better than the whole.
  void ByPart(const ra::IndexedMesh& mesh)
  {
    const double h = Settings.EdgeLength;
    std::vector<PartRemesh> byPart;
    std::vector<PartSettings> partSettings;
    std::vector<ra::Vec3> partPoints;
    std::vector<std::array<int, 3>> partTriangles;
    ra::ImprovementResult sum;
    for (size_t i = 0; i < Parts.size(); ++i)
    {
      // A small part at the asked length would be a few slivers, far from its shape.
      PartSettings part = Settings;
      const double fit = std::max(SmallestPartEdgeRatio * h,
        std::sqrt(4.0 * PartArea[i] / (std::sqrt(3.0) * MinimumPartTriangles)));
      if (fit < h)
      {
        part.EdgeLength = fit;
        part.MinimumEdgeLength = Settings.MinimumEdgeLength * fit / h;
      }
      partSettings.push_back(part);
    }
    // Parts are independent (each has its own mesh and virtual geometry): on every core, the
    // largest first, each core taking the next as it comes free, so that the largest few do not
    // queue on one core. Taken in part order, the result is the one a part-by-part run gives.
    byPart.resize(Parts.size());
    std::vector<size_t> order(Parts.size());
    std::iota(order.begin(), order.end(), size_t(0));
    std::stable_sort(
      order.begin(), order.end(), [&](size_t a, size_t b) { return PartArea[a] > PartArea[b]; });
    ra::RunOnEveryCore(order,
      vtkSMPTools::GetEstimatedNumberOfThreads(),
      [&](size_t i) { byPart[i] = RemeshPartAsAsked(Parts[i], partSettings[i], true, true); });
    Progress(0.95);
    // The parts together, and their results summed.
    auto combine = [&]()
    {
      partPoints.clear();
      partTriangles.clear();
      sum = ra::ImprovementResult();
      for (const PartRemesh& r : byPart)
      {
        AppendMesh(r.Points, r.Triangles, partPoints, partTriangles);
        sum.BadTriangles += r.Result.BadTriangles;
        sum.Intersections += r.Result.Intersections;
        sum.Degenerate += r.Result.Degenerate;
      }
    };
    combine();
    // Parts closer than an edge length to each other could have been remeshed into each
    // other, or offset into each other by MatchVolume: the combination's crossings, counted
    // once the offsets that meet are undone.
    const bool none = Remeshed.empty() || Remeshed[0].Triangles.empty();
    size_t crossings = 0;
    auto countCrossings = [&]()
    {
      crossings = ra::CountSelfIntersections(partPoints, partTriangles, h);
      UndoOffsetsThatMeet(byPart,
        partPoints,
        partTriangles,
        h,
        Settings.MinimumAngle,
        Settings.MaximumAngle,
        crossings);
    };
    countCrossings();
    // The off-surface repairs and the crumples' fills keep a part clear of itself, not of the
    // others: a part they moved into another is remeshed again on its surface, without them.
    if (crossings > 0)
    {
      const std::vector<char> cross = PartsThatCross(byPart, partPoints, partTriangles, h);
      bool again = false;
      for (size_t i = 0; i < byPart.size(); ++i)
      {
        if (cross[i] && (byPart[i].OffSurface || byPart[i].Refilled))
        {
          PartSettings onSurface = partSettings[i];
          onSurface.OffSurfaceReach = 0;
          onSurface.RefillCrumples = false;
          byPart[i] = RemeshPartAsAsked(Parts[i], onSurface, true, true);
          again = true;
        }
      }
      if (again)
      {
        combine();
        countCrossings();
      }
    }
    if (crossings == 0)
    {
      if (none || sum < Remeshed[0].Result)
      {
        Remeshed = std::move(byPart);
        Points = std::move(partPoints);
        Triangles = std::move(partTriangles);
      }
    }
    else if (none)
    {
      Remeshed = { RemeshPartAsAsked(mesh, Settings, true, true) };
      Points = Remeshed[0].Points;
      Triangles = Remeshed[0].Triangles;
    }
  }

  const PartSettings Settings;
  const std::function<void(double)>& Progress;
  std::vector<ra::IndexedMesh> Parts;
  std::vector<double> PartArea;
  std::vector<PartRemesh> Remeshed; ///< the parts of the mesh kept (one: the whole surface)
  std::vector<ra::Vec3> Points;
  std::vector<std::array<int, 3>> Triangles;
};
}

std::string RemeshSurface(IndexedMesh mesh,
  const RemeshSettings& settings,
  RemeshReport& report,
  const std::function<void(double)>& progress)
{
  report = RemeshReport();
  SurfaceRemesh remesh(settings, progress);
  if (!remesh.TakeParts(mesh, report))
  {
    std::ostringstream why;
    why << "every part of the surface has less area than one triangle of " << report.SpeckEdge
        << " mm edges";
    return why.str();
  }
  remesh.Run(mesh);
  remesh.Report(report);
  return std::string();
}
}

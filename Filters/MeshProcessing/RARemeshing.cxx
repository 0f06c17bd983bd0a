#include "RARemeshing.h"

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
/// The settings a part is remeshed with: the asked ones, and what the tries change.
struct PartSettings : ra::RemeshSettings
{
  explicit PartSettings(const ra::RemeshSettings& asked)
    : ra::RemeshSettings(asked)
  {
  }
  /// Where an earlier try left input vertices off the mesh or triangles outside the bounds:
  /// edges shortened around them.
  std::vector<ra::Vec3> RefineSpots;
  /// ImprovementOptions::OffSurfaceReach and RefillCrumples.
  double OffSurfaceReach = 0.5;
  bool RefillCrumples = true;
};

/// Around a spot an earlier try left unfollowed, edges of this fraction of the target length,
/// within this many target lengths of it.
constexpr double RefinedEdgeRatio = 0.35, RefinedRadius = 2.0;
/// An input vertex farther than this fraction of the target length from the mesh is off it.
constexpr double FarFromMesh = 0.4;
/// A uniform mesh that leaves an input vertex farther off than this fraction of its edge length
/// is tried once more with shorter edges there (see RemeshPartAsAsked).
constexpr double FarRetryRatio = 0.6;

/// Remeshed part by part, a part with less area than this many triangles of the asked length
/// would come out as a handful of slivers: it gets the edge length that gives it this many, but
/// no less than this fraction of the asked one (a part of no area would have its edges bisected
/// without end).
constexpr double MinimumPartTriangles = 40, SmallestPartEdgeRatio = 0.1;

/// A part whose fronts fail and whose local remesh keeps bad triangles is tried again at this
/// fraction of its edge length.
constexpr double FinerEdgeRatio = 0.5;

/// A graded edge length may grow by this much per mm along the surface: slow enough that the
/// triangles between a small edge and a large one can all be well shaped.
constexpr double SizeGradation = 0.3;

/// What remeshing one closed part gave.
struct PartRemesh
{
  std::vector<ra::Vec3> Points;
  std::vector<std::array<int, 3>> Triangles;
  ra::ImprovementResult Result;
  bool FrontCompleted = false;
  int Attempts = 0;
  vtkIdType FrontTriangles = 0, FrontCrossings = 0;
  std::string Fallback;       ///< why local operations replaced the front, if they did
  bool GaveUpGrading = false; ///< graded edges were asked, uniform ones did better
  bool Retried = false;       ///< kept from a try at another edge length
  bool Finer = false;         ///< kept from the try at FinerEdgeRatio of the edge length
  std::vector<ra::Vec3> Far;  ///< input vertices off the mesh (graded tries only)
  /// Uniform tries: the input vertices left more than FarRetryRatio of an edge off the mesh, and
  /// the farthest distance of any the pulls left off (0: none).
  std::vector<ra::Vec3> FarOff;
  double Farthest = 0;
  bool RefinedAtTips = false; ///< kept from the try with shorter edges around FarOff
  double EdgeLength = 0;      ///< of the try kept
  /// Points before MatchVolume's offset (the same triangles): parts offset into each other
  /// go back to these.
  std::vector<ra::Vec3> OnSurface;
  bool Offset = false;     ///< MatchVolume moved a vertex
  bool OffSurface = false; ///< the off-surface repairs' edits were kept (ImprovementResult)
  bool Refilled = false;   ///< crumples were filled anew (ImprovementResult)
};

double SurfaceArea(const std::vector<ra::Vec3>& points,
  const std::vector<std::array<int, 3>>& triangles)
{
  double area = 0;
  for (const auto& t : triangles)
  {
    area += 0.5 * ra::Norm(ra::AreaVector(points[t[0]], points[t[1]], points[t[2]]));
  }
  return area;
}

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

PartRemesh RemeshPart(ra::IndexedMesh mesh, const PartSettings& settings, bool local);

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

/// The surface a part is remeshed over: its input (long edges bisected), the input's topology
/// and area, its virtual geometry, and the edge lengths asked over it.
struct PartSurface
{
  PartSurface(ra::IndexedMesh input, const PartSettings& settings)
    : Mesh(std::move(input))
    , InputTopology(ra::ClosedMeshTopology(Mesh.Points.size(), Mesh.Triangles))
    , Area(SurfaceArea(Mesh.Points, Mesh.Triangles))
    , Sizing(settings.EdgeLength)
  {
    const double h = settings.EdgeLength;
    // Large input triangles (the caps and slivers of a reconstruction) would make large
    // patches: bisected to the target size first (the surface is unchanged).
    ra::RefineLongEdges(Mesh, h);
    Geometry.Build(Mesh.Points, Mesh.Triangles, h);
    if (settings.Graded)
    {
      Sizing.GradeByCurvature(
        Geometry, settings.MaximumEdgeTurn, settings.MinimumEdgeLength, SizeGradation);
    }
    if (!settings.RefineSpots.empty())
    {
      Sizing.RefineAround(
        Geometry, settings.RefineSpots, RefinedRadius * h, RefinedEdgeRatio * h, SizeGradation);
    }
  }

  ra::IndexedMesh Mesh;
  ra::Topology InputTopology;
  double Area;
  ra::VirtualGeometry Geometry;
  ra::SizingField Sizing;
};

/// Features thinner than the edge length (slice-cap rims, narrow lobes) would be cut across:
/// the mesh is pulled onto input vertices farther than this share of an edge from it (half an
/// edge leaves rims further off with the same angles; less pulls vertices out of shape).
constexpr double PullTolerance = 0.4;
/// The front's mesh must cover this share of the input's area.
constexpr double CoveredArea = 0.85;
/// Every input vertex must have the improved front's mesh within this many edges; almost every
/// one has it within NearInput, which a small box answers first.
constexpr double CoverReach = 2.0, NearInput = 0.5;
/// Fronts from this many seeds at most, grown this many at a time (one per core).
constexpr int FrontSeeds = 4, SeedsTogether = 2;
/// Rounds of refinement of a front's mesh, and of the input's where local operations take over.
constexpr int FrontIterations = 3, LocalIterations = 8;

/// The improvement's options for a part.
ra::ImprovementOptions ImprovementFor(const PartSurface& surface, const PartSettings& settings)
{
  ra::ImprovementOptions options;
  options.EdgeLength = settings.EdgeLength;
  options.Sizing = surface.Sizing.IsUniform() ? nullptr : &surface.Sizing;
  options.MinimumAngle = settings.MinimumAngle;
  options.MaximumAngle = settings.MaximumAngle;
  options.Input = &surface.Mesh.Points;
  options.Tolerance = PullTolerance * settings.EdgeLength;
  options.OffSurfaceReach = settings.OffSurfaceReach;
  options.RefillCrumples = settings.RefillCrumples;
  options.Iterations = std::min(settings.ImprovementIterations, FrontIterations);
  return options;
}

/// Fronts from up to FrontSeeds seeds over a part, and their improvement. Where the fronts meet
/// depends on where they start: a front that had to force its last holes shut is tried again
/// from other seeds, and the first clean one wins (or, with uniform edges, the first tangled one
/// the improvement mends within the bounds). Fronts that closed but cut through themselves are
/// kept, fewest crossings first, for the improvement to mend.
class FrontSearch
{
public:
  FrontSearch(const PartSurface& surface, ra::ImprovementOptions& options, PartRemesh& out)
    : Surface(surface)
    , Options(options)
    , Out(out)
  {
  }

  /// Seeds are grown two at a time on two cores (the geometry is safe to share); the results
  /// are taken in seed order, so the mesh is the one a seed-by-seed search would keep.
  void Run(bool graded)
  {
    for (int first = 0; first < FrontSeeds && !Clean && !Done(); first += SeedsTogether)
    {
      std::array<Front, SeedsTogether> fronts;
      std::array<std::string, SeedsTogether> reasons;
      std::array<bool, SeedsTogether> ok{};
      vtkSMPTools::For(0,
        SeedsTogether,
        1,
        [&](vtkIdType begin, vtkIdType end)
        {
          for (vtkIdType k = begin; k < end; ++k)
          {
            ok[k] = Grow(first + static_cast<int>(k), fronts[k], reasons[k]);
          }
        });
      for (int k = 0; k < SeedsTogether && !Clean; ++k)
      {
        Out.Attempts = first + k + 1;
        if (!ok[k])
        {
          Why = reasons[k];
        }
        else if (fronts[k].Crossings == 0)
        {
          Clean = std::make_unique<Front>(std::move(fronts[k]));
        }
        else
        {
          Why = "self-intersections where the fronts met";
          Tangled.push_back(std::move(fronts[k]));
        }
      }
      std::stable_sort(Tangled.begin(),
        Tangled.end(),
        [](const Front& x, const Front& y) { return x.Crossings < y.Crossings; });
      // With uniform edges, the least tangled front is improved before more seeds are grown,
      // and kept if that mends it within the bounds: another pair of fronts costs about as much
      // as the mending. A mended front still outside the bounds is weighed against what the
      // next seeds give. Graded edges go on to a clean front, which follows fins more closely.
      if (!Clean && !graded)
      {
        const auto next =
          std::find_if(Tangled.begin(), Tangled.end(), [](const Front& f) { return !f.Improved; });
        if (next != Tangled.end())
        {
          Improve(*next);
        }
      }
    }
    if (Clean)
    {
      Improve(*Clean);
    }
    for (size_t i = 0; i < Tangled.size() && !Mended(); ++i)
    {
      if (!Tangled[i].Improved)
      {
        Improve(Tangled[i]);
      }
    }
  }

  /// An improved front's mesh that cuts through itself nowhere.
  bool Mended() const { return Editable && Result.Intersections == 0; }

  std::unique_ptr<ra::EditableMesh> Editable; ///< the best improved front's mesh
  ra::ImprovementResult Result;               ///< its improvement's
  std::string Why;                            ///< why the last front fell short

private:
  struct Front
  {
    std::vector<ra::Vec3> Points;
    std::vector<std::array<int, 3>> Triangles;
    std::vector<int> Locations; ///< the flat triangle each point was placed on
    size_t Crossings = 0;
    bool Improved = false;
  };

  bool Done() const { return Mended() && Result.BadTriangles == 0; }

  /// A front from one seed, checked; false with the reason when it does not qualify.
  bool Grow(int seed, Front& front, std::string& reason) const
  {
    bool ok = ra::AdvancingFrontTriangulation(Surface.Geometry,
      Surface.Sizing,
      seed,
      front.Points,
      front.Triangles,
      front.Locations,
      reason);
    if (ok)
    {
      reason = ra::CheckTriangleMesh(front.Points.size(), front.Triangles, true);
      ok = reason.empty();
    }
    // Fronts closing across a narrow tunnel or gap would fill a handle or join two parts;
    // fronts meeting across a thin neck could close with part of the surface left uncovered.
    if (ok && ra::ClosedMeshTopology(front.Points.size(), front.Triangles) != Surface.InputTopology)
    {
      reason = "the front's mesh has another genus or number of parts than the input";
      ok = false;
    }
    if (ok && SurfaceArea(front.Points, front.Triangles) < CoveredArea * Surface.Area)
    {
      reason = "the front closed with part of the surface left uncovered";
      ok = false;
    }
    if (ok)
    {
      front.Crossings =
        ra::CountSelfIntersections(front.Points, front.Triangles, Options.EdgeLength);
    }
    return ok;
  }

  /// Improves \a front; its mesh is kept when it covers the input and beats the best so far.
  void Improve(Front& front)
  {
    front.Improved = true;
    // Located from where the front placed them: a walk of a step or two, where a search of
    // the whole surface for each point took as long as a round of smoothing.
    auto candidate = std::make_unique<ra::EditableMesh>(
      Surface.Geometry, front.Points, front.Triangles, &front.Locations);
    Options.StartsClear = front.Crossings == 0;
    const ra::ImprovementResult r = ra::ImproveMesh(*candidate, Options);
    // A front that met itself across a thin neck leaves what lies beyond uncovered.
    if (!Covers(*candidate))
    {
      Why = "the front closed with part of the surface left uncovered";
      return;
    }
    if (!Editable || r < Result)
    {
      Editable = std::move(candidate);
      Result = r;
      Out.FrontTriangles = static_cast<vtkIdType>(front.Triangles.size());
      Out.FrontCrossings = static_cast<vtkIdType>(front.Crossings);
    }
  }

  /// Whether every input vertex has \a mesh within CoverReach edges.
  bool Covers(const ra::EditableMesh& mesh) const
  {
    const double h = Options.EdgeLength;
    const auto& points = Surface.Mesh.Points;
    std::atomic<bool> uncovered{ false };
    vtkSMPTools::For(0,
      static_cast<vtkIdType>(points.size()),
      [&](vtkIdType begin, vtkIdType end)
      {
        for (vtkIdType i = begin; i < end && !uncovered; ++i)
        {
          const ra::Vec3& x = points[i];
          if (!mesh.HasTriangleWithin(x, NearInput * h) &&
            !mesh.HasTriangleWithin(x, CoverReach * h))
          {
            uncovered = true;
          }
        }
      });
    return !uncovered;
  }

  const PartSurface& Surface;
  ra::ImprovementOptions& Options;
  PartRemesh& Out;
  std::vector<Front> Tangled;
  std::unique_ptr<Front> Clean;
};

/// No front completed, or every front's mesh still cuts through itself where the fronts met:
/// the input remeshed by local operations (each keeps a mesh clear), kept if it does better.
void FallBackToLocal(const PartSurface& surface,
  const PartSettings& settings,
  ra::ImprovementOptions& options,
  FrontSearch& fronts,
  PartRemesh& out)
{
  options.Iterations = std::max(settings.ImprovementIterations, LocalIterations);
  options.StartsClear = false; // the input may cut through itself
  auto local = std::make_unique<ra::EditableMesh>(
    surface.Geometry, surface.Mesh.Points, surface.Mesh.Triangles);
  const ra::ImprovementResult other = ra::ImproveMesh(*local, options);
  std::ostringstream message;
  if (!fronts.Editable)
  {
    message << "The advancing front did not complete (" << fronts.Why
            << "); remeshing the input by local operations.";
  }
  else
  {
    message << "The advancing front's mesh still cuts through itself in "
            << fronts.Result.Intersections << " places; "
            << (other < fronts.Result
                   ? "remeshing the input by local operations did better and is kept."
                   : "remeshing the input by local operations did not do better.");
  }
  out.Fallback = message.str();
  if (!fronts.Editable || other < fronts.Result)
  {
    fronts.Editable = std::move(local);
    fronts.Result = other;
    out.FrontCompleted = false;
  }
}

/// The part's mesh as it comes out: the chords of its flat triangles under the curved surface
/// given back their volume by an offset, and the input vertices it leaves off.
void FinishPart(const PartSurface& surface,
  const PartSettings& settings,
  const ra::ImprovementOptions& options,
  ra::EditableMesh& editable,
  const ra::ImprovementResult& result,
  PartRemesh& out)
{
  const double h = settings.EdgeLength;
  const auto& input = surface.Mesh;
  out.OnSurface = editable.Positions();
  const double before = ra::EnclosedVolume(editable.Positions(), editable.LiveTriangles());
  out.Offset =
    ra::MatchVolume(editable, options, ra::EnclosedVolume(input.Points, input.Triangles)) != before;
  out.Result = result;
  out.OffSurface = result.OffSurface;
  out.Refilled = result.Refilled;
  out.Points = editable.Positions();
  out.Triangles = editable.LiveTriangles();
  out.EdgeLength = h;
  if (!settings.Graded)
  {
    // Only the input vertices the pulls left off can be far: a few hundred distances.
    for (int i : result.OffInput)
    {
      const ra::Vec3& x = input.Points[i];
      ra::Vec3 closest;
      const double d = editable.Nearest(x, 2 * h, closest) < 0 ? 2 * h : ra::Distance(closest, x);
      out.Farthest = std::max(out.Farthest, d);
      if (d > FarRetryRatio * h)
      {
        out.FarOff.push_back(x);
      }
    }
    return;
  }
  std::vector<char> far(input.Points.size(), 0);
  vtkSMPTools::For(0,
    static_cast<vtkIdType>(input.Points.size()),
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType i = begin; i < end; ++i)
      {
        far[i] = !editable.HasTriangleWithin(input.Points[i], FarFromMesh * h);
      }
    });
  for (size_t i = 0; i < far.size(); ++i)
  {
    if (far[i])
    {
      out.Far.push_back(input.Points[i]);
    }
  }
}

/// Fronts, their improvement, and (with \a local) the fall-back to local operations, on one
/// closed surface (one connected part, or the whole mesh). Without \a local, a surface the
/// fronts fail on comes back with Fallback said and no triangles.
PartRemesh RemeshPart(ra::IndexedMesh mesh, const PartSettings& settings, bool local)
{
  PartRemesh out;
  const PartSurface surface(std::move(mesh), settings);
  ra::ImprovementOptions options = ImprovementFor(surface, settings);
  FrontSearch fronts(surface, options, out);
  fronts.Run(settings.Graded);
  out.FrontCompleted = fronts.Editable != nullptr;
  if (!fronts.Mended() && !local)
  {
    out.Fallback = "the advancing front fell short";
    out.FrontCompleted = false;
    return out;
  }
  if (!fronts.Mended())
  {
    FallBackToLocal(surface, settings, options, fronts, out);
  }
  FinishPart(surface, settings, options, *fronts.Editable, fronts.Result, out);
  return out;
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
    // Parts are independent (each has its own mesh and virtual geometry): on every core, one
    // part a task, the largest first so that a big part does not start last. Taken in part
    // order, the result is the one a part-by-part run gives.
    byPart.resize(Parts.size());
    std::vector<size_t> order(Parts.size());
    std::iota(order.begin(), order.end(), size_t(0));
    std::stable_sort(
      order.begin(), order.end(), [&](size_t a, size_t b) { return PartArea[a] > PartArea[b]; });
    vtkSMPTools::For(0,
      static_cast<vtkIdType>(order.size()),
      1,
      [&](vtkIdType begin, vtkIdType end)
      {
        for (vtkIdType k = begin; k < end; ++k)
        {
          const size_t i = order[k];
          byPart[i] = RemeshPartAsAsked(Parts[i], partSettings[i], true, true);
        }
      });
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

#include "vtkRAAdvancingFrontRemeshing.h"

#include "RAAdvancingFront.h"
#include "RAEditableMesh.h"
#include "RAIndexedMesh.h"
#include "RAMeshImprovement.h"
#include "RASizingField.h"
#include "RAVirtualGeometry.h"

#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMath.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <memory>
#include <sstream>

vtkStandardNewMacro(vtkRAAdvancingFrontRemeshing);

namespace
{
/// The filter's settings a part is remeshed with.
struct PartSettings
{
  double EdgeLength;
  double MinimumAngle, MaximumAngle;
  int ImprovementIterations;
  bool Graded;
  double MaximumEdgeTurn; ///< radians
  double MinimumEdgeLength;
  /// Where an earlier graded try left input vertices off the mesh or triangles outside the
  /// bounds: edges shortened around them.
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
/// part was offset into another part, or within a twentieth of an edge of one (frog organ 13's
/// model made tetgen abort so), it takes back its points from before the offset around those
/// spots, within one, two, then four edges, and all of them if it still meets one then or if
/// going back round the spots left triangles outside [\a minimum, \a maximum] degrees. (Going
/// back whole parts lost frog organ 13 at 4.5 mm slices 4.5% of its second largest part's volume,
/// and the model 1.1%.) In \a parts and in the combination; \a crossings is the combination's
/// count of intersecting pairs, kept current.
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

/// RemeshPart, tried again where it falls short. Graded edges (when asked) are kept where they do
/// as well as uniform ones: a part whose graded fronts fail, or whose graded mesh keeps triangles
/// outside the bounds, is remeshed with uniform edges too (on the clinicians' stomach the graded
/// fronts closed over a knife-edge rim into non-manifold vertices, where uniform ones close
/// clean). Where the fronts meet, and so what the repairs are left with, changes from one edge
/// length to the next, and a mesh left with bad triangles at one length is usually clean at
/// another (frog organ 2 at 0.90, 0.95, 0.97, 1.03, 1.05 and 1.10 of its edge: five of six
/// clean, against [17.4, 130.6] degrees at 1.00): a part still not clean is remeshed at 3%
/// shorter and then 3% longer edges, and the first clean mesh is kept, or else the best. (A third
/// try, 6% shorter, took frog organ 13, 189 parts, from 55 s to 127 s for no better mesh.)
/// Without \a retry, no tries at other edge lengths (a surface of several parts is then tried
/// again part by part, so that one part's bad triangles do not send every part round again).
PartRemesh RemeshPartAsAsked(const ra::IndexedMesh& mesh,
  const PartSettings& settings,
  bool local,
  bool retry)
{
  // A mesh beats no mesh (fronts that failed without the local fall-back), then the fewer
  // intersecting, degenerate and bad triangles; ties go to the earlier try.
  auto better = [](const PartRemesh& a, const PartRemesh& b)
  {
    if (a.Triangles.empty() != b.Triangles.empty())
    {
      return !a.Triangles.empty();
    }
    return a.Result < b.Result;
  };
  PartRemesh best;
  if (settings.Graded)
  {
    best = RemeshPart(mesh, settings, false);
    // What the curvature did not grade finely enough (a fin the reconstruction leaves where a
    // liver's lobe meets its body, thinner than the shortest graded edge; triangles left
    // outside the bounds): graded again, with shorter edges around it.
    if (!best.Triangles.empty() && (!IsClean(best) || !best.Far.empty()))
    {
      PartSettings refined = settings;
      refined.RefineSpots = BadSpots(best, settings.MinimumAngle, settings.MaximumAngle);
      refined.RefineSpots.insert(refined.RefineSpots.end(), best.Far.begin(), best.Far.end());
      PartRemesh other = RemeshPart(mesh, refined, false);
      if (IsClean(other) && (!IsClean(best) || other.Far.size() < best.Far.size()))
      {
        best = std::move(other);
      }
    }
    if (IsClean(best))
    {
      return best;
    }
  }
  PartSettings uniform = settings;
  uniform.Graded = false;
  int retries = 0;
  for (double factor : { 1.0, 0.97, 1.03 })
  {
    uniform.EdgeLength = factor * settings.EdgeLength;
    PartRemesh other = RemeshPart(mesh, uniform, local);
    other.GaveUpGrading = settings.Graded;
    other.Retried = retries++ > 0;
    const bool first = factor == 1.0 && !settings.Graded;
    if (first || better(other, best))
    {
      best = std::move(other);
    }
    // Without the local fall-back, fronts that fail at the asked length hand the surface to the
    // part-by-part remeshing, which tries again part by part.
    if (IsClean(best) || (!local && best.Triangles.empty()) || !retry)
    {
      break;
    }
  }
  // A tip or fin thinner than an edge that the pulls did not reach (the benchmark's fine liver
  // with its points rounded to floats, as a file keeps them, kept a cone tip 1.51 mm off at
  // 2.245 mm edges): a clean uniform mesh that leaves input vertices more than FarRetryRatio of an
  // edge off is remeshed once more with shorter edges around them, as a graded one is, and that
  // mesh is kept when it is clean too and comes closer.
  // Only where the fronts completed: a part they fail on would fall back to local operations
  // again.
  if (retry && !settings.Graded && IsClean(best) && best.FrontCompleted && !best.FarOff.empty())
  {
    PartSettings refined = uniform;
    refined.EdgeLength = best.EdgeLength;
    refined.RefineSpots = best.FarOff;
    PartRemesh other = RemeshPart(mesh, refined, local);
    if (IsClean(other) && other.Farthest < best.Farthest)
    {
      other.Retried = best.Retried;
      other.RefinedAtTips = true;
      best = std::move(other);
    }
  }
  // Fronts close handles narrower than an edge, the genus check turns them down, and the local
  // operations that take over keep bad triangles at those handles, where the edges are far
  // shorter than the rest (frog organ 13's three largest parts, genus 129, 25 and 13: 662, 56
  // and 53 bad triangles at 4.75 mm edges; 177, 4 and 1 at half that). Such a part is remeshed at
  // shorter edges, with more faces than asked where its shape needs them, and kept if better.
  // (A fall-back already within the bounds cannot be beaten: it is not tried again.)
  if (retry && best.Result.BadTriangles > 0 && !best.FrontCompleted)
  {
    uniform.EdgeLength = FinerEdgeRatio * settings.EdgeLength;
    PartRemesh finer = RemeshPart(mesh, uniform, local);
    finer.GaveUpGrading = settings.Graded;
    finer.Finer = true;
    if (better(finer, best))
    {
      best = std::move(finer);
    }
  }
  return best;
}

/// Fronts from up to four seeds, their improvement, and (with \a local) the fall-back to local
/// operations, on one closed surface (one connected part, or the whole mesh). Without \a local,
/// a surface the fronts fail on comes back with Fallback said and no triangles.
PartRemesh RemeshPart(ra::IndexedMesh mesh, const PartSettings& settings, bool local)
{
  const double h = settings.EdgeLength;
  PartRemesh out;
  // Large input triangles (the caps and slivers of a reconstruction) would make large patches:
  // bisect them to the target size first (the surface is unchanged).
  const ra::Topology topology = ra::ClosedMeshTopology(mesh.Points.size(), mesh.Triangles);
  const double area = SurfaceArea(mesh.Points, mesh.Triangles);
  ra::RefineLongEdges(mesh, h);
  ra::VirtualGeometry geometry;
  geometry.Build(mesh.Points, mesh.Triangles, h);
  ra::SizingField sizing(h);
  if (settings.Graded)
  {
    sizing.GradeByCurvature(
      geometry, settings.MaximumEdgeTurn, settings.MinimumEdgeLength, SizeGradation);
  }
  if (!settings.RefineSpots.empty())
  {
    sizing.RefineAround(
      geometry, settings.RefineSpots, RefinedRadius * h, RefinedEdgeRatio * h, SizeGradation);
  }

  // Where the fronts meet depends on where they start: a front that had to force its last holes
  // shut is tried again from other seeds, and the first clean one wins (or, with uniform edges,
  // the first tangled one the improvement mends within the bounds). Fronts that closed but cut
  // through themselves are kept, fewest crossings first, for the improvement to mend.
  struct Front
  {
    std::vector<ra::Vec3> Points;
    std::vector<std::array<int, 3>> Triangles;
    std::vector<int> Locations; ///< the flat triangle each point was placed on
    size_t Crossings = 0;
    bool Improved = false;
  };
  std::vector<Front> tangled;
  std::unique_ptr<Front> clean;
  std::string why;
  // A front from one seed, checked; false with the reason when it does not qualify.
  auto grow = [&](int seed, Front& front, std::string& reason)
  {
    bool ok = ra::AdvancingFrontTriangulation(
      geometry, sizing, seed, front.Points, front.Triangles, front.Locations, reason);
    if (ok)
    {
      reason = ra::CheckTriangleMesh(front.Points.size(), front.Triangles, true);
      ok = reason.empty();
    }
    // Fronts closing across a narrow tunnel or gap would fill a handle or join two parts; fronts
    // meeting across a thin neck could close with part of the surface left uncovered.
    if (ok && ra::ClosedMeshTopology(front.Points.size(), front.Triangles) != topology)
    {
      reason = "the front's mesh has another genus or number of parts than the input";
      ok = false;
    }
    if (ok && SurfaceArea(front.Points, front.Triangles) < 0.85 * area)
    {
      reason = "the front closed with part of the surface left uncovered";
      ok = false;
    }
    if (ok)
    {
      front.Crossings = ra::CountSelfIntersections(front.Points, front.Triangles, h);
    }
    return ok;
  };
  ra::ImprovementOptions options;
  options.EdgeLength = h;
  options.Sizing = sizing.IsUniform() ? nullptr : &sizing;
  options.MinimumAngle = settings.MinimumAngle;
  options.MaximumAngle = settings.MaximumAngle;
  // Features thinner than the edge length (slice-cap rims, narrow lobes) would be cut across:
  // the mesh is pulled onto input vertices farther than 0.4 edge from it (half an edge left the
  // liver's rims 1.55 mm off at 2.2 mm edges; 0.4 brings them to 1.3 mm with the same angles,
  // 0.3 pulls the bowel's vertices out of shape).
  options.Input = &mesh.Points;
  options.Tolerance = 0.4 * h;
  options.OffSurfaceReach = settings.OffSurfaceReach;
  options.RefillCrumples = settings.RefillCrumples;

  // The clean front improved; else the tangled ones, until one comes out clear.
  std::unique_ptr<ra::EditableMesh> editable;
  ra::ImprovementResult result;
  options.Iterations = std::min(settings.ImprovementIterations, 3);
  auto improve = [&](Front& front)
  {
    front.Improved = true;
    // Located from where the front placed them: a walk of a step or two, where a search of the
    // whole surface for each point took as long as a round of smoothing.
    auto candidate =
      std::make_unique<ra::EditableMesh>(geometry, front.Points, front.Triangles, &front.Locations);
    options.StartsClear = front.Crossings == 0;
    const ra::ImprovementResult r = ra::ImproveMesh(*candidate, options);
    // A front that met itself across a thin neck leaves what lies beyond uncovered (a frog
    // organ's protrusion, 6 mm long): every input vertex must have the mesh within two edges.
    std::atomic<bool> uncovered{ false };
    vtkSMPTools::For(0,
      static_cast<vtkIdType>(mesh.Points.size()),
      [&](vtkIdType begin, vtkIdType end)
      {
        for (vtkIdType i = begin; i < end && !uncovered; ++i)
        {
          // Almost every vertex has the mesh within half an edge: a small box answers first.
          const ra::Vec3& x = mesh.Points[i];
          if (!candidate->HasTriangleWithin(x, 0.5 * h) && !candidate->HasTriangleWithin(x, 2 * h))
          {
            uncovered = true;
          }
        }
      });
    if (uncovered)
    {
      why = "the front closed with part of the surface left uncovered";
      return;
    }
    if (!editable || r < result)
    {
      editable = std::move(candidate);
      result = r;
      out.FrontTriangles = static_cast<vtkIdType>(front.Triangles.size());
      out.FrontCrossings = static_cast<vtkIdType>(front.Crossings);
    }
  };
  // Seeds are grown two at a time on two cores (the geometry is safe to share); the results are
  // taken in seed order, so the mesh is the one a seed-by-seed search would keep.
  constexpr int seeds = 4, together = 2;
  auto mended = [&]() { return editable && result.Intersections == 0; };
  auto done = [&]() { return mended() && result.BadTriangles == 0; };
  for (int first = 0; first < seeds && !clean && !done(); first += together)
  {
    std::array<Front, together> fronts;
    std::array<std::string, together> reasons;
    std::array<bool, together> ok{};
    vtkSMPTools::For(0,
      together,
      1,
      [&](vtkIdType begin, vtkIdType end)
      {
        for (vtkIdType k = begin; k < end; ++k)
        {
          ok[k] = grow(first + static_cast<int>(k), fronts[k], reasons[k]);
        }
      });
    for (int k = 0; k < together && !clean; ++k)
    {
      out.Attempts = first + k + 1;
      if (!ok[k])
      {
        why = reasons[k];
      }
      else if (fronts[k].Crossings == 0)
      {
        clean = std::make_unique<Front>(std::move(fronts[k]));
      }
      else
      {
        why = "self-intersections where the fronts met";
        tangled.push_back(std::move(fronts[k]));
      }
    }
    std::stable_sort(tangled.begin(),
      tangled.end(),
      [](const Front& x, const Front& y) { return x.Crossings < y.Crossings; });
    // With uniform edges, the least tangled front is improved before more seeds are grown, and
    // kept if that mends it within the angle bounds: another pair of fronts costs about as much
    // as the mending (0.4-0.6 s on the benchmark's fine liver). A mended front still outside
    // the bounds is weighed against what the next seeds give (the breast case's body kept 2 bad
    // triangles from one). Graded edges go on to a clean front: on the fine liver the mended
    // graded front left a fin 2.8 mm off, the clean one came within 1.3 mm.
    if (!clean && !settings.Graded)
    {
      const auto next =
        std::find_if(tangled.begin(), tangled.end(), [](const Front& f) { return !f.Improved; });
      if (next != tangled.end())
      {
        improve(*next);
      }
    }
  }

  if (clean)
  {
    improve(*clean);
  }
  for (size_t i = 0; i < tangled.size() && !mended(); ++i)
  {
    if (!tangled[i].Improved)
    {
      improve(tangled[i]);
    }
  }
  out.FrontCompleted = editable != nullptr;
  if (!mended() && !local)
  {
    out.Fallback = "the advancing front fell short";
    out.FrontCompleted = false;
    return out;
  }
  if (!mended())
  {
    // No front completed, or every front's mesh still cuts through itself where the fronts met.
    // Remeshing the input by local operations (each keeps a mesh clear) is kept if it does
    // better.
    options.Iterations = std::max(settings.ImprovementIterations, 8);
    options.StartsClear = false; // the input may cut through itself
    auto local = std::make_unique<ra::EditableMesh>(geometry, mesh.Points, mesh.Triangles);
    const ra::ImprovementResult other = ra::ImproveMesh(*local, options);
    std::ostringstream message;
    if (!editable)
    {
      message << "The advancing front did not complete (" << why
              << "); remeshing the input by local operations.";
    }
    else
    {
      message << "The advancing front's mesh still cuts through itself in " << result.Intersections
              << " places; "
              << (other < result ? "remeshing the input by local operations did better and is kept."
                                 : "remeshing the input by local operations did not do better.");
    }
    out.Fallback = message.str();
    if (!editable || other < result)
    {
      editable = std::move(local);
      result = other;
      out.FrontCompleted = false;
    }
  }
  // The chords of the flat triangles under the curved surface: the volume is given back by
  // an offset (frog organ 1's thin parts at 1.86 mm edges lost 4.7% of theirs).
  out.OnSurface = editable->X;
  const double before = ra::EnclosedVolume(editable->X, editable->LiveTriangles());
  out.Offset =
    ra::MatchVolume(*editable, options, ra::EnclosedVolume(mesh.Points, mesh.Triangles)) != before;
  out.Result = result;
  out.OffSurface = result.OffSurface;
  out.Refilled = result.Refilled;
  out.Points = editable->X;
  out.Triangles = editable->LiveTriangles();
  out.EdgeLength = h;
  if (!settings.Graded)
  {
    // Only the input vertices the pulls left off can be far: a few hundred distances, where a
    // test of every input vertex would cost a twentieth of the fine liver's remesh.
    for (int i : result.OffInput)
    {
      const ra::Vec3& x = mesh.Points[i];
      ra::Vec3 closest;
      const double d = editable->Nearest(x, 2 * h, closest) < 0 ? 2 * h : ra::Distance(closest, x);
      out.Farthest = std::max(out.Farthest, d);
      if (d > FarRetryRatio * h)
      {
        out.FarOff.push_back(x);
      }
    }
  }
  else
  {
    std::vector<char> far(mesh.Points.size(), 0);
    vtkSMPTools::For(0,
      static_cast<vtkIdType>(mesh.Points.size()),
      [&](vtkIdType begin, vtkIdType end)
      {
        for (vtkIdType i = begin; i < end; ++i)
        {
          far[i] = !editable->HasTriangleWithin(mesh.Points[i], FarFromMesh * h);
        }
      });
    for (size_t i = 0; i < far.size(); ++i)
    {
      if (far[i])
      {
        out.Far.push_back(mesh.Points[i]);
      }
    }
  }
  return out;
}
}

int vtkRAAdvancingFrontRemeshing::RequestData(vtkInformation*,
  vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  this->AdvancingFrontCompleted = false;
  this->FrontTriangles = 0;
  this->AdvancingFrontAttempts = 0;
  this->FrontSelfIntersections = 0;
  this->RemainingBadTriangles = 0;
  this->RemainingSelfIntersections = 0;
  this->EffectiveEdgeLength = 0;
  this->UniformParts = 0;
  this->RetriedParts = 0;
  this->TipRefinedParts = 0;
  this->FinerParts = 0;
  ra::IndexedMesh mesh;
  const std::string problem = ra::ImportTriangleMesh(input, true, mesh);
  if (!problem.empty())
  {
    vtkErrorMacro("Cannot remesh: " << problem << ".");
    return 0;
  }
  if (mesh.MergedPoints > 0 || mesh.DroppedTriangles > 0)
  {
    vtkWarningMacro("Merged " << mesh.MergedPoints << " duplicate points and dropped "
                              << mesh.DroppedTriangles << " triangles with a repeated corner.");
  }
  double area = 0, edges = 0;
  for (const auto& t : mesh.Triangles)
  {
    const ra::Vec3 &a = mesh.Points[t[0]], &b = mesh.Points[t[1]], &c = mesh.Points[t[2]];
    area += 0.5 * ra::Norm(ra::AreaVector(a, b, c));
    edges += ra::Distance(a, b) + ra::Distance(b, c) + ra::Distance(c, a);
  }
  double h = this->TargetEdgeLength;
  if (h <= 0 && this->TargetNumberOfFaces > 0)
  {
    h = std::sqrt(4.0 * area / (std::sqrt(3.0) * static_cast<double>(this->TargetNumberOfFaces)));
  }
  if (h <= 0)
  {
    h = edges / (3.0 * mesh.Triangles.size());
  }
  // A closed surface needs a few triangles across its smallest dimension.
  if (!(h > 0) || area / (std::sqrt(3.0) / 4.0 * h * h) < 20)
  {
    vtkErrorMacro("The target edge length " << h << " mm is too large for a surface of area "
                                            << area << " mm^2 (fewer than 20 triangles).");
    return 0;
  }
  this->EffectiveEdgeLength = h;

  // Fronts over the whole surface first. Where they fail (a tunnel a front would close, a fold it
  // cannot mend) and the surface has several parts, the parts are remeshed one by one: a part
  // the fronts fail on falls back to local operations alone, the others keep their front mesh.
  PartSettings settings{ h,
    this->MinimumAngle,
    this->MaximumAngle,
    this->ImprovementIterations,
    this->GradeByCurvature,
    vtkMath::RadiansFromDegrees(this->MaximumEdgeTurn),
    this->MinimumEdgeLengthRatio * h };
  // A part with less area than one triangle of the smallest part edge length is below what any
  // remesh can resolve, and one of no area (flattened onto a line) hung the improvement's
  // searches: such parts are left out, and said so.
  const double triangleArea = std::sqrt(3.0) / 4.0 * h * h;
  const double speckArea = SmallestPartEdgeRatio * SmallestPartEdgeRatio * triangleArea;
  std::vector<ra::IndexedMesh> parts;
  std::vector<double> partArea;
  size_t specks = 0;
  for (ra::IndexedMesh& p : ra::ConnectedParts(mesh))
  {
    const double a = SurfaceArea(p.Points, p.Triangles);
    if (a < speckArea)
    {
      ++specks;
      continue;
    }
    parts.push_back(std::move(p));
    partArea.push_back(a);
  }
  if (specks > 0)
  {
    vtkWarningMacro("Left out " << specks << " of " << specks + parts.size()
                                << " parts of the surface with less area than " << speckArea
                                << " mm^2 (one triangle of " << SmallestPartEdgeRatio * h
                                << " mm edges).");
    if (parts.empty())
    {
      vtkErrorMacro("Cannot remesh: every part of the surface has less area than one triangle of "
        << SmallestPartEdgeRatio * h << " mm edges.");
      return 0;
    }
    mesh = ra::IndexedMesh();
    for (const ra::IndexedMesh& p : parts)
    {
      AppendMesh(p.Points, p.Triangles, mesh.Points, mesh.Triangles);
    }
  }
  const bool several = parts.size() > 1;
  // A part smaller than MinimumPartTriangles of the asked length gets a length of its own (see
  // the loop below), so a surface with one goes part by part from the start.
  const bool smallParts = several &&
    std::any_of(partArea.begin(),
      partArea.end(),
      [&](double a) { return a < MinimumPartTriangles * triangleArea; });
  std::vector<PartRemesh> remeshed;
  std::vector<ra::Vec3> points;
  std::vector<std::array<int, 3>> triangles;
  if (!smallParts)
  {
    remeshed = { RemeshPartAsAsked(mesh, settings, !several, !several) };
    points = remeshed[0].Points;
    triangles = remeshed[0].Triangles;
  }
  this->UpdateProgress(0.4);
  if (several && (smallParts || !IsClean(remeshed[0])))
  {
    std::vector<PartRemesh> byPart;
    std::vector<PartSettings> partSettings;
    std::vector<ra::Vec3> partPoints;
    std::vector<std::array<int, 3>> partTriangles;
    ra::ImprovementResult sum;
    for (size_t i = 0; i < parts.size(); ++i)
    {
      // The frog's one-slice wafers (1.6 mm^2, six triangles within the bounds) came out at
      // 1.3 mm edges with angles of 25.7 degrees; at 0.3 mm they are within the bounds again,
      // in their shape.
      PartSettings part = settings;
      const double fit = std::max(SmallestPartEdgeRatio * h,
        std::sqrt(4.0 * partArea[i] / (std::sqrt(3.0) * MinimumPartTriangles)));
      if (fit < h)
      {
        part.EdgeLength = fit;
        part.MinimumEdgeLength = settings.MinimumEdgeLength * fit / h;
      }
      byPart.push_back(RemeshPartAsAsked(parts[i], part, true, true));
      partSettings.push_back(part);
      this->UpdateProgress(0.4 + 0.55 * static_cast<double>(i + 1) / parts.size());
    }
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
    // Parts closer than an edge length to each other could have been remeshed into each other,
    // or offset into each other by MatchVolume (frog organ 13: four pairs of triangles): the
    // combination's crossings, counted once the offsets that meet are undone.
    const bool none = remeshed.empty() || remeshed[0].Triangles.empty();
    size_t crossings = 0;
    auto countCrossings = [&]()
    {
      crossings = ra::CountSelfIntersections(partPoints, partTriangles, h);
      UndoOffsetsThatMeet(byPart,
        partPoints,
        partTriangles,
        h,
        settings.MinimumAngle,
        settings.MaximumAngle,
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
          byPart[i] = RemeshPartAsAsked(parts[i], onSurface, true, true);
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
      if (none || sum < remeshed[0].Result)
      {
        remeshed = std::move(byPart);
        points = std::move(partPoints);
        triangles = std::move(partTriangles);
      }
    }
    else if (none)
    {
      remeshed = { RemeshPartAsAsked(mesh, settings, true, true) };
      points = remeshed[0].Points;
      triangles = remeshed[0].Triangles;
    }
  }

  this->AdvancingFrontCompleted = true;
  size_t fallbacks = 0;
  const PartRemesh* firstFallback = nullptr;
  for (const PartRemesh& r : remeshed)
  {
    this->AdvancingFrontCompleted = this->AdvancingFrontCompleted && r.FrontCompleted;
    this->FrontTriangles += r.FrontTriangles;
    this->FrontSelfIntersections += r.FrontCrossings;
    this->AdvancingFrontAttempts = std::max(this->AdvancingFrontAttempts, r.Attempts);
    this->RemainingBadTriangles += r.Result.BadTriangles;
    this->RemainingSelfIntersections += r.Result.Intersections;
    this->UniformParts += r.GaveUpGrading ? 1 : 0;
    this->RetriedParts += r.Retried ? 1 : 0;
    this->TipRefinedParts += r.RefinedAtTips ? 1 : 0;
    this->FinerParts += r.Finer ? 1 : 0;
    if (!r.Fallback.empty())
    {
      firstFallback = firstFallback ? firstFallback : &r;
      ++fallbacks;
    }
  }
  if (fallbacks > 0 && remeshed.size() == 1)
  {
    vtkWarningMacro(<< firstFallback->Fallback);
  }
  else if (fallbacks > 0)
  {
    vtkWarningMacro("In " << fallbacks << " of " << remeshed.size()
                          << " parts of the surface the advancing front fell short (the first: "
                          << firstFallback->Fallback << ")");
  }
  if (this->RemainingSelfIntersections > 0)
  {
    vtkWarningMacro(<< this->RemainingSelfIntersections
                    << " pairs of triangles still cut through each other.");
  }
  if (this->RemainingBadTriangles > 0)
  {
    // Said, not hidden: the mesh is valid but not all of it is as well shaped as asked.
    vtkWarningMacro(<< this->RemainingBadTriangles << " triangles remain outside the angle bounds ["
                    << this->MinimumAngle << ", " << this->MaximumAngle << "] degrees.");
  }

  output->ShallowCopy(ra::ExportTriangleMesh(points, triangles));
  vtkNew<vtkDoubleArray> length;
  length->SetName("TargetEdgeLength");
  length->InsertNextValue(h);
  output->GetFieldData()->AddArray(length);
  this->UpdateProgress(1.0);
  return 1;
}

void vtkRAAdvancingFrontRemeshing::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "TargetEdgeLength: " << this->TargetEdgeLength << "\n";
  os << indent << "TargetNumberOfFaces: " << this->TargetNumberOfFaces << "\n";
  os << indent << "MinimumAngle: " << this->MinimumAngle << "\n";
  os << indent << "MaximumAngle: " << this->MaximumAngle << "\n";
  os << indent << "ImprovementIterations: " << this->ImprovementIterations << "\n";
  os << indent << "GradeByCurvature: " << this->GradeByCurvature << "\n";
  os << indent << "MaximumEdgeTurn: " << this->MaximumEdgeTurn << "\n";
  os << indent << "MinimumEdgeLengthRatio: " << this->MinimumEdgeLengthRatio << "\n";
  os << indent << "AdvancingFrontCompleted: " << this->AdvancingFrontCompleted << "\n";
  os << indent << "EffectiveEdgeLength: " << this->EffectiveEdgeLength << "\n";
  os << indent << "FrontTriangles: " << this->FrontTriangles << "\n";
  os << indent << "AdvancingFrontAttempts: " << this->AdvancingFrontAttempts << "\n";
  os << indent << "FrontSelfIntersections: " << this->FrontSelfIntersections << "\n";
  os << indent << "RemainingBadTriangles: " << this->RemainingBadTriangles << "\n";
  os << indent << "RemainingSelfIntersections: " << this->RemainingSelfIntersections << "\n";
  os << indent << "UniformParts: " << this->UniformParts << "\n";
  os << indent << "RetriedParts: " << this->RetriedParts << "\n";
  os << indent << "TipRefinedParts: " << this->TipRefinedParts << "\n";
  os << indent << "FinerParts: " << this->FinerParts << "\n";
}

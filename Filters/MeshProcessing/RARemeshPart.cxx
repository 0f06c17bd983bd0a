#include "RARemeshPart.h"

#include "RAAdvancingFront.h"
#include "RAEditableMesh.h"
#include "RASizingField.h"
#include "RAVirtualGeometry.h"

#include "vtkSMPTools.h"

#include <algorithm>
#include <atomic>
#include <memory>
#include <sstream>

namespace ra
{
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

namespace
{
/// Around a spot an earlier try left unfollowed, edges of this fraction of the target length,
/// within this many target lengths of it.
constexpr double RefinedEdgeRatio = 0.35, RefinedRadius = 2.0;
/// An input vertex farther than this fraction of the target length from the mesh is off it.
constexpr double FarFromMesh = 0.4;
/// A uniform mesh that leaves an input vertex farther off than this fraction of its edge length
/// is tried once more with shorter edges there (see RemeshPartAsAsked).
constexpr double FarRetryRatio = 0.6;

/// A graded edge length may grow by this much per mm along the surface: slow enough that the
/// triangles between a small edge and a large one can all be well shaped.
constexpr double SizeGradation = 0.3;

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

/// The options of the local fall-back, from the part's \a options: more rounds of refinement,
/// and an input that may cut through itself.
ra::ImprovementOptions LocalOptions(ra::ImprovementOptions options, const PartSettings& settings)
{
  options.Iterations = std::max(settings.ImprovementIterations, LocalIterations);
  options.StartsClear = false;
  return options;
}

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
  /// \a local: the part may fall back to local operations (FallBackToLocal).
  FrontSearch(const PartSurface& surface,
    const PartSettings& settings,
    ra::ImprovementOptions& options,
    bool local,
    PartRemesh& out)
    : Surface(surface)
    , Settings(settings)
    , Options(options)
    , LocalAllowed(local)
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
        if (next != Tangled.end() && TangledWorthImproving())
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
        if (!TangledWorthImproving())
        {
          break;
        }
        Improve(Tangled[i]);
      }
    }
  }

  /// An improved front's mesh that cuts through itself nowhere.
  bool Mended() const { return Editable && Result.Intersections == 0; }

  /// The input remeshed by local operations (each keeps a mesh clear), made once; its result.
  const ra::ImprovementResult& MakeLocal()
  {
    if (!Local)
    {
      Local = std::make_unique<ra::EditableMesh>(
        Surface.Geometry, Surface.Mesh.Points, Surface.Mesh.Triangles);
      LocalResult = ra::ImproveMesh(*Local, LocalOptions(Options, Settings));
    }
    return LocalResult;
  }
  std::unique_ptr<ra::EditableMesh> Local; ///< MakeLocal's mesh, until taken
  ra::ImprovementResult LocalResult;       ///< and its improvement's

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

  /// Whether one more tangled front is worth improving. A front improved that still cuts
  /// through itself hands the part to the local fall-back unless a later one is mended, which
  /// seldom happens: the fall-back is made then, and one with nothing left to mend ends the
  /// tangled fronts' improvement (it would take the part whenever none is mended).
  bool TangledWorthImproving()
  {
    if (!LocalAllowed || !Editable || Mended())
    {
      return true;
    }
    return ra::ImprovementResult() < MakeLocal();
  }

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
  const PartSettings& Settings;
  ra::ImprovementOptions& Options;
  const bool LocalAllowed;
  PartRemesh& Out;
  std::vector<Front> Tangled;
  std::unique_ptr<Front> Clean;
};

/// No front completed, or every front's mesh still cuts through itself where the fronts met:
/// the input remeshed by local operations (each keeps a mesh clear), kept if it does better.
void FallBackToLocal(const PartSettings& settings,
  ra::ImprovementOptions& options,
  FrontSearch& fronts,
  PartRemesh& out)
{
  const ra::ImprovementResult other = fronts.MakeLocal();
  std::unique_ptr<ra::EditableMesh> local = std::move(fronts.Local);
  options = LocalOptions(options, settings); // what the local mesh had, for FinishPart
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
}

PartRemesh RemeshPart(ra::IndexedMesh mesh, const PartSettings& settings, bool local)
{
  PartRemesh out;
  const PartSurface surface(std::move(mesh), settings);
  ra::ImprovementOptions options = ImprovementFor(surface, settings);
  FrontSearch fronts(surface, settings, options, local, out);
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
    FallBackToLocal(settings, options, fronts, out);
  }
  FinishPart(surface, settings, options, *fronts.Editable, fronts.Result, out);
  return out;
}
}

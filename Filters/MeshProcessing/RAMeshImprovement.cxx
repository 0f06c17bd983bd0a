#include "RAMeshImprover.h"

#include "vtkSMPTools.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <tuple>

namespace ra
{
namespace
{
/// MatchVolume's rules.
struct VolumeTuning
{
  static constexpr int Passes = 8;
  /// The share of the volume it stops within.
  static constexpr double Tolerance = 1e-4;
  /// The largest offset a pass makes, as a share of the edge length: small enough for the
  /// first-order step to stay a good guess.
  static constexpr double Step = 0.05;
  /// Edges whose triangles' normals meet at a cosine below this (a turn of more than 120
  /// degrees) hold their corners.
  static constexpr double FoldCosine = -0.5;
};
}

double EnclosedVolume(const std::vector<Vec3>& points,
  const std::vector<std::array<int, 3>>& triangles)
{
  double sum = 0;
  for (const auto& f : triangles)
  {
    sum += Dot(points[f[0]], Cross(points[f[1]], points[f[2]]));
  }
  return sum / 6.0;
}

double MatchVolume(EditableMesh& mesh, const ImprovementOptions& options, double volume)
{
  MeshImprover improver(mesh, options);
  auto enclosed = [&]() { return EnclosedVolume(mesh.Positions(), mesh.LiveTriangles()); };
  const size_t n = mesh.VertexCount();
  std::vector<char> held(n, 0);
  // Knife edges and folds stay as they are: offsets along the bisector of an edge whose
  // triangles turn by more than 120 degrees bring its facets near each other.
  for (size_t t = 0; t < mesh.TriangleCount(); ++t)
  {
    if (mesh.IsDead(t))
    {
      continue;
    }
    const auto& f = mesh.Corners(t);
    const Vec3 nt =
      Normalized(AreaVector(mesh.Position(f[0]), mesh.Position(f[1]), mesh.Position(f[2])));
    for (int k = 0; k < 3; ++k)
    {
      int t1, c, t2, d;
      if (mesh.EdgeTriangles(f[k], f[(k + 1) % 3], t1, c, t2, d))
      {
        const int other = t1 == static_cast<int>(t) ? t2 : t1;
        const auto& g = mesh.Corners(other);
        if (Dot(nt,
              Normalized(
                AreaVector(mesh.Position(g[0]), mesh.Position(g[1]), mesh.Position(g[2])))) <
          VolumeTuning::FoldCosine)
        {
          held[f[0]] = held[f[1]] = held[f[2]] = held[c] = held[d] = 1;
        }
      }
    }
  }
  std::vector<Vec3> gradient(n);
  double now = enclosed();
  for (int pass = 0; pass < VolumeTuning::Passes &&
       std::abs(volume - now) > VolumeTuning::Tolerance * std::abs(volume);
       ++pass)
  {
    // The volume's gradient at a vertex is a sixth of its star's area vectors (the terms of the
    // vertex itself cancel round the fan): moving v by d along it changes the volume by
    // d * |gradient|.
    double rate = 0;
    for (size_t v = 0; v < n; ++v)
    {
      gradient[v] = Vec3();
      if (mesh.IsVertexDead(v) || mesh.StarOf(v).empty() || held[v])
      {
        continue;
      }
      for (int t : mesh.StarOf(v))
      {
        const auto& f = mesh.Corners(t);
        gradient[v] +=
          AreaVector(mesh.Position(f[0]), mesh.Position(f[1]), mesh.Position(f[2])) / 6.0;
      }
      rate += Norm(gradient[v]);
    }
    if (rate <= 0)
    {
      break;
    }
    const double limit = VolumeTuning::Step * options.EdgeLength;
    const double offset = std::max(-limit, std::min(limit, (volume - now) / rate));
    // On every core (EditableMesh::ForEachVertexInBlocks); a vertex whose edit is put off there
    // is held only when it is refused on its second visit.
    mesh.ForEachVertexInBlocks(
      [&](int iv)
      {
        const size_t v = static_cast<size_t>(iv);
        const double g = Norm(gradient[v]);
        if (g <= 0)
        {
          return;
        }
        const Vec3 x = mesh.Position(v) + gradient[v] * (offset / g);
        // Triangle by triangle (StarScore's worst of the star would let one leave the bounds
        // while a worse one gets better).
        bool keeps = true;
        for (int t : mesh.StarOf(v))
        {
          const auto& f = mesh.Corners(t);
          Vec3 c[3] = { mesh.Position(f[0]), mesh.Position(f[1]), mesh.Position(f[2]) };
          for (int k = 0; k < 3; ++k)
          {
            c[k] = f[k] == iv ? x : c[k];
          }
          keeps = keeps &&
            improver.Score(c[0], c[1], c[2]) >=
              std::min(
                improver.Score(mesh.Position(f[0]), mesh.Position(f[1]), mesh.Position(f[2])), 1.0);
        }
        // Nor may it bring the mesh near itself elsewhere (a tetrahedral mesher gives up where
        // facets nearly touch), unless it was nearer still before.
        const double clearance = ImprovementTuning::Clearance * options.EdgeLength;
        if (keeps)
        {
          const double after = mesh.Clearance(iv, x, clearance);
          keeps = after >= clearance || after >= mesh.Clearance(iv, mesh.Position(v), clearance);
          if (EditableMesh::Deferred())
          {
            return;
          }
        }
        if ((!keeps || !mesh.Displace(iv, x, improver.Turn(ImprovementTuning::MoveTurn))) &&
          !EditableMesh::Deferred())
        {
          held[v] = 1;
        }
      });
    now = enclosed();
  }
  return now;
}

int CountBadTriangles(const EditableMesh& mesh, double minimumAngle, double maximumAngle)
{
  const double cosMinimum = std::cos(minimumAngle / Degrees);
  const double cosMaximum = std::cos(maximumAngle / Degrees);
  int bad = 0;
  for (size_t t = 0; t < mesh.TriangleCount(); ++t)
  {
    const auto& f = mesh.Corners(t);
    bad += !mesh.IsDead(t) &&
      OutsideAngles(
        mesh.Position(f[0]), mesh.Position(f[1]), mesh.Position(f[2]), cosMinimum, cosMaximum);
  }
  return bad;
}

namespace
{
/// The budgets of ImproveMesh's stages. Which mesh comes out is sensitive to the local
/// searches, so a larger budget is not better on every surface: these are the smallest that
/// leave no triangle outside the bounds on the shared cases, checked by the remeshing tests.
struct ImprovementPlan
{
  /// Untangling rounds after the refinement; each that finds nothing to untangle ends them.
  static constexpr int UntangleRounds = 12;
  /// Refinement rounds that bring regions filled anew (long chords) to size.
  static constexpr int RefineAfterFill = 2;
  static constexpr int RefineAfterRefill = 3;
  /// Passes of PullTowardInput: a pulled vertex can leave a neighbour the nearest to another.
  static constexpr int PullPasses = 3;
  /// Repair rounds without a gain before the repairs stop, and before each widening of the
  /// turn limits (by RelaxStep, up to RelaxLimit: creases hold vertices back).
  static constexpr int StaleRounds = 8;
  static constexpr int StaleBeforeRelax = 3;
  static constexpr double RelaxStep = 15;  ///< degrees
  static constexpr double RelaxLimit = 45; ///< degrees
  /// Shakes after the repairs stall: small ones first, then larger ones that move vertices out
  /// of reach of the spot the repairs keep coming back to; repair rounds after each.
  static constexpr int Shakes = 24;
  static constexpr int SmallShakes = 8;
  static constexpr double SmallShake = 0.15; ///< of the edge length
  static constexpr double LargeShake = 0.3;  ///< of the edge length
  static constexpr int RoundsAfterShake = 6;
  /// Rounds of crumple fills, and how many rings round a cluster a fill may take in.
  static constexpr int RefillRounds = 4;
  static constexpr int RefillRings = 6;
  /// Rounds of fin-tip pulls: each round's new corners give the next nearer ones to pull.
  static constexpr int FinRounds = 4;
  /// The randomised search: edits per bad triangle, within bounds, and how many seeds.
  static constexpr int SearchEditsPerBad = 2000;
  static constexpr int SearchEditsFewest = 10000;
  static constexpr int SearchEditsMost = 40000;
  static constexpr unsigned SearchSeeds = 3;
  /// Off-surface passes (each RepairOffSurface, repairs, RepairOffSurface again) and the
  /// passes in a row without a gain that end them; then off-surface searches from other seeds.
  static constexpr unsigned OffSurfacePasses = 16;
  static constexpr unsigned OffSurfaceStale = 3;
  static constexpr int OffSurfaceRounds = 20;
  static constexpr int RepairsBetweenOffSurface = 4;
  static constexpr unsigned OffSurfaceSeeds[] = { 11, 12, 13 };
};

/// How many edits the randomised search gets for \a bad triangles outside the bounds.
int SearchBudget(int bad)
{
  return std::min(
    std::max(ImprovementPlan::SearchEditsPerBad * bad, ImprovementPlan::SearchEditsFewest),
    ImprovementPlan::SearchEditsMost);
}

/// A mesh to come back to: the best one a stage has met, by an order of measures. Stages
/// record what they reach (Record), or keep it only when it is better and else go back
/// (KeepOrGoBack); the copy follows the mesh by its edits (EditableMesh::CopyStateFrom).
class Checkpoint
{
public:
  Checkpoint(EditableMesh& mesh, const ImprovementResult& measure)
    : Mesh(mesh)
    , Copy(mesh)
    , Measure(measure)
  {
  }

  /// The mesh as it is, measured \a now, becomes the checkpoint.
  void Take(const ImprovementResult& now)
  {
    Measure = now;
    Copy.CopyStateFrom(Mesh);
  }
  /// Takes the mesh when it measures better than the checkpoint; whether it did.
  bool Record(const ImprovementResult& now)
  {
    if (!(now < Measure))
    {
      return false;
    }
    Take(now);
    return true;
  }
  /// Takes the mesh when \a better says its measure \a now beats the checkpoint's, else goes
  /// back to the checkpoint's mesh; whether it took it.
  template<typename Better>
  bool KeepOrGoBack(const ImprovementResult& now, Better better)
  {
    if (better(now, Measure))
    {
      Take(now);
      return true;
    }
    GoBack();
    return false;
  }
  /// Back to the checkpoint's mesh.
  void GoBack() { Mesh.CopyStateFrom(Copy); }
  /// Back to the checkpoint's mesh when the mesh, measured \a now, is worse.
  void GoBackIfWorse(const ImprovementResult& now)
  {
    if (Measure < now)
    {
      GoBack();
    }
  }

  EditableMesh& Mesh;
  EditableMesh Copy;
  ImprovementResult Measure;
};

/// One run of ImproveMesh: the improver, the best mesh met, and the stages, in their order.
class ImprovementRun
{
public:
  ImprovementRun(EditableMesh& mesh, const ImprovementOptions& options)
    : Mesh(mesh)
    , Options(options)
    , Improver(mesh, options)
  {
  }

  /// Intersecting, degenerate and bad triangles as the mesh is now.
  ImprovementResult Measure()
  {
    ImprovementResult r;
    r.Intersections = Improver.CountIntersections();
    r.Degenerate = Improver.CountDegenerate();
    r.BadTriangles = Improver.CountOutside();
    return r;
  }

  /// Edge lengths toward the target, valences toward six, tangential smoothing (the pmp and
  /// CGAL isotropic remeshing loop), then the triangles where the fronts met untangled.
  void RefineAndUntangle()
  {
    for (int i = 0; i < Options.Iterations; ++i)
    {
      Improver.Refine();
    }
    for (int round = 0; round < ImprovementPlan::UntangleRounds; ++round)
    {
      Improver.ResolveIntersections();
    }
    if (Improver.Refilled)
    {
      for (int i = 0; i < ImprovementPlan::RefineAfterFill; ++i)
      {
        Improver.Refine();
      }
      Improver.ResolveIntersections();
    }
    Improver.PullTowardInput(ImprovementPlan::PullPasses);
    Best.emplace(Mesh, Measure());
  }

  /// Repairs are local and greedy, and on a hard surface a round can leave more bad triangles
  /// than it mended: rounds until they stall (widening the turn limits on the way), then shakes
  /// of the bad triangles' neighbourhoods from the best mesh, each followed by repairs. Ends on
  /// the best mesh met.
  void RepairUntilStalled()
  {
    int stale = 0;
    for (int round = 0; round < Options.RepairRounds && Best->Measure.BadTriangles > 0 &&
         stale < ImprovementPlan::StaleRounds;
         ++round)
    {
      stale = RepairRound() ? 0 : stale + 1;
      if (stale == ImprovementPlan::StaleBeforeRelax &&
        Improver.Relax < ImprovementPlan::RelaxLimit)
      {
        Improver.Relax += ImprovementPlan::RelaxStep;
        stale = 0;
      }
    }
    for (int shake = 1; shake <= ImprovementPlan::Shakes && Best->Measure.BadTriangles > 0; ++shake)
    {
      Best->GoBackIfWorse(Measure());
      const double step = shake <= ImprovementPlan::SmallShakes ? ImprovementPlan::SmallShake
                                                                : ImprovementPlan::LargeShake;
      Improver.Shake(step * Options.EdgeLength, static_cast<unsigned>(shake));
      for (int round = 0;
           round < ImprovementPlan::RoundsAfterShake && Best->Measure.BadTriangles > 0;
           ++round)
      {
        RepairRound();
      }
    }
    Best->GoBackIfWorse(Measure());
  }

  /// Crumples the repairs could not get out of (MeshImprover::RefillBadClusters): filled anew,
  /// brought to size and repaired, kept when that leaves a better mesh. Rounds go on while they
  /// do better: a fill that meets a crumple's edge leaves the rest of it to the next. With
  /// \a bands, bands round tubes thinner than an edge are stitched anew too.
  void RefillCrumples(bool bands)
  {
    for (int round = 0; round < ImprovementPlan::RefillRounds && Best->Measure.BadTriangles > 0;
         ++round)
    {
      const ImprovementResult before = Best->Measure;
      Checkpoint start(Mesh, before);
      if (Improver.RefillBadClusters(ImprovementPlan::RefillRings, bands) == 0)
      {
        return;
      }
      for (int i = 0; i < ImprovementPlan::RefineAfterRefill; ++i)
      {
        Improver.Refine();
      }
      Improver.Active.clear();
      Improver.ResolveIntersections();
      Best->Take(Measure());
      RepairUntilStalled();
      if (!(Best->Measure < before))
      {
        start.GoBack();
        Best->Take(before);
        return;
      }
      Refilled = true;
    }
  }

  /// The repairs' widest turn limits from here on: creases held some vertices back before.
  void RelaxTurnLimits() { Improver.Relax = ImprovementPlan::RelaxLimit; }

  /// A fin thinner than an edge whose tip no corner reaches without spoiling its star: the
  /// longest edge of the triangle nearest the tip is split and the new vertex pulled, then
  /// repaired; kept when that leaves no worse a mesh and fewer vertices far. Rounds go on while
  /// they get further. A round that does not is tried again from its start with the nearest
  /// triangle's other edges allowed too (where the longest edge's split would make a needle
  /// and is refused), and kept only if that gets further.
  void PullFinTips()
  {
    size_t far = Improver.PullTowardInput(ImprovementPlan::PullPasses);
    for (int round = 0; round < ImprovementPlan::FinRounds && far > 0; ++round)
    {
      const ImprovementResult pulled = Measure();
      Checkpoint start(Mesh, pulled);
      size_t left = far;
      if (FinRound(false, pulled, far, left))
      {
        far = left;
        continue;
      }
      start.GoBackIfWorse(Measure());
      // The other edges change the round only where a longest edge's split was refused.
      if (Improver.RefusedLongestSplits == 0)
      {
        break;
      }
      Checkpoint stalled(Mesh, pulled);
      start.GoBack();
      if (!FinRound(true, pulled, far, left))
      {
        stalled.GoBack();
        break;
      }
      far = left;
    }
  }

  /// Where bad triangles are left, the randomised search (MeshImprover::Search), kept when it
  /// does no worse. Which edits win is chaotic, so a search that stalls is followed by more
  /// from its best mesh, drawn from other seeds.
  void SearchRandomly()
  {
    for (unsigned seed = 1; seed <= ImprovementPlan::SearchSeeds; ++seed)
    {
      const ImprovementResult start = Measure();
      if (start.BadTriangles == 0)
      {
        break;
      }
      Checkpoint saved(Mesh, start);
      Improver.Search(SearchBudget(start.BadTriangles), seed);
      saved.GoBackIfWorse(Measure());
    }
  }

  /// Off the surface, where bad triangles are still left (MeshImprover::RepairOffSurface):
  /// passes of those repairs with the surface's between them, each kept when it does better,
  /// until a few in a row do not; then the search again with off-surface moves among its edits.
  void RepairOffSurface()
  {
    if (Options.OffSurfaceReach <= 0 || Measure().BadTriangles == 0)
    {
      return;
    }
    const ImprovementResult start = Measure();
    Checkpoint fewest(Mesh, start);
    // Fewer intersecting, then bad triangles, then degenerate ones, and no more degenerate
    // than at the start: a triangle of no area could make a tetrahedral mesher give up.
    auto fewer = [&start](const ImprovementResult& a, const ImprovementResult& b)
    {
      return a.Degenerate <= start.Degenerate &&
        std::tie(a.Intersections, a.BadTriangles, a.Degenerate) <
        std::tie(b.Intersections, b.BadTriangles, b.Degenerate);
    };
    for (unsigned pass = 0, stale = 0; pass < ImprovementPlan::OffSurfacePasses &&
         stale < ImprovementPlan::OffSurfaceStale && fewest.Measure.BadTriangles > 0;
         ++pass)
    {
      Improver.RepairOffSurface(ImprovementPlan::OffSurfaceRounds, pass);
      for (int round = 0; round < ImprovementPlan::RepairsBetweenOffSurface; ++round)
      {
        Improver.Repair();
      }
      Improver.RepairOffSurface(ImprovementPlan::OffSurfaceRounds, pass);
      stale = fewest.KeepOrGoBack(Measure(), fewer) ? 0 : stale + 1;
    }
    Improver.SearchOffSurface = true;
    for (unsigned seed : ImprovementPlan::OffSurfaceSeeds)
    {
      if (fewest.Measure.BadTriangles == 0)
      {
        break;
      }
      Improver.Search(SearchBudget(fewest.Measure.BadTriangles), seed);
      fewest.KeepOrGoBack(Measure(), fewer);
    }
    Improver.SearchOffSurface = false;
    OffSurface = OffSurface || fewer(fewest.Measure, start);
  }

  /// The fills once more at the end, bands too, and the off-surface repairs after them: a band
  /// round a thin tube filled early sends the later stages elsewhere.
  void RefillAtTheEnd()
  {
    if (!Options.RefillCrumples || Measure().BadTriangles == 0)
    {
      return;
    }
    Best->Take(Measure());
    RefillCrumples(true);
    RepairOffSurface();
  }

  ImprovementResult Result()
  {
    ImprovementResult result = Measure();
    result.OffInput = Improver.OffInput();
    result.OffSurface = OffSurface;
    result.Refilled = Refilled;
    return result;
  }

private:
  /// One round of repairs; whether it beat the best mesh (then recorded).
  bool RepairRound()
  {
    Improver.Repair();
    Improver.ResolveIntersections();
    return Best->Record(Measure());
  }

  /// One try of a fin-tip round; whether it got further than \a far (\a left vertices far
  /// after it) with a mesh no worse than \a pulled.
  bool FinRound(bool anyEdge, const ImprovementResult& pulled, size_t far, size_t& left)
  {
    Improver.RefusedLongestSplits = 0;
    Improver.PullTowardInput(ImprovementPlan::PullPasses, true, anyEdge);
    Best->Take(Measure());
    RepairUntilStalled();
    left = Improver.PullTowardInput(ImprovementPlan::PullPasses);
    return !(pulled < Measure()) && left < far;
  }

  EditableMesh& Mesh;
  const ImprovementOptions& Options;
  MeshImprover Improver;
  std::optional<Checkpoint> Best;
  bool Refilled = false;   ///< RefillCrumples kept a fill
  bool OffSurface = false; ///< RepairOffSurface kept an edit
};
}

ImprovementResult ImproveMesh(EditableMesh& mesh, const ImprovementOptions& options)
{
  ImprovementRun run(mesh, options);
  run.RefineAndUntangle();
  run.RepairUntilStalled();
  if (options.RefillCrumples)
  {
    run.RefillCrumples(false);
  }
  run.RelaxTurnLimits();
  run.PullFinTips();
  run.SearchRandomly();
  run.RepairOffSurface();
  run.RefillAtTheEnd();
  return run.Result();
}
}

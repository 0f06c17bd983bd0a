#include "RAMeshImprover.h"

#include "vtkSMPTools.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <tuple>

namespace ra
{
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
  auto enclosed = [&]() { return EnclosedVolume(mesh.X, mesh.LiveTriangles()); };
  const size_t n = mesh.X.size();
  std::vector<char> held(n, 0);
  // Knife edges and folds stay as they are: across an edge whose triangles turn by more than
  // 120 degrees, offsets along the bisector brought facets so near each other that tetgen gave
  // up on frog organ 13's model ("two facets nearly overlap").
  for (size_t t = 0; t < mesh.T.size(); ++t)
  {
    if (mesh.Dead[t])
    {
      continue;
    }
    const auto& f = mesh.T[t];
    const Vec3 nt = Normalized(AreaVector(mesh.X[f[0]], mesh.X[f[1]], mesh.X[f[2]]));
    for (int k = 0; k < 3; ++k)
    {
      int t1, c, t2, d;
      if (mesh.EdgeTriangles(f[k], f[(k + 1) % 3], t1, c, t2, d))
      {
        const int other = t1 == static_cast<int>(t) ? t2 : t1;
        const auto& g = mesh.T[other];
        if (Dot(nt, Normalized(AreaVector(mesh.X[g[0]], mesh.X[g[1]], mesh.X[g[2]]))) < -0.5)
        {
          held[f[0]] = held[f[1]] = held[f[2]] = held[c] = held[d] = 1;
        }
      }
    }
  }
  std::vector<Vec3> gradient(n);
  double now = enclosed();
  for (int pass = 0; pass < 8 && std::abs(volume - now) > 1e-4 * std::abs(volume); ++pass)
  {
    // The volume's gradient at a vertex is a sixth of its star's area vectors (the terms of the
    // vertex itself cancel round the fan): moving v by d along it changes the volume by
    // d * |gradient|.
    double rate = 0;
    for (size_t v = 0; v < n; ++v)
    {
      gradient[v] = Vec3();
      if (mesh.VertexDead[v] || mesh.Star[v].empty() || held[v])
      {
        continue;
      }
      for (int t : mesh.Star[v])
      {
        const auto& f = mesh.T[t];
        gradient[v] += AreaVector(mesh.X[f[0]], mesh.X[f[1]], mesh.X[f[2]]) / 6.0;
      }
      rate += Norm(gradient[v]);
    }
    if (rate <= 0)
    {
      break;
    }
    // A twentieth of an edge at most in a pass: the first-order step stays a good guess.
    const double limit = 0.05 * options.EdgeLength;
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
        const Vec3 x = mesh.X[v] + gradient[v] * (offset / g);
        // Triangle by triangle (StarScore's worst of the star would let one leave the bounds
        // while a worse one gets better).
        bool keeps = true;
        for (int t : mesh.Star[v])
        {
          const auto& f = mesh.T[t];
          Vec3 c[3] = { mesh.X[f[0]], mesh.X[f[1]], mesh.X[f[2]] };
          for (int k = 0; k < 3; ++k)
          {
            c[k] = f[k] == iv ? x : c[k];
          }
          keeps = keeps &&
            improver.Score(c[0], c[1], c[2]) >=
              std::min(improver.Score(mesh.X[f[0]], mesh.X[f[1]], mesh.X[f[2]]), 1.0);
        }
        // Nor may it bring the mesh near itself elsewhere (tetgen aborted on frog organ 13's model
        // where the offset had closed gaps): closer than a twentieth of an edge to a triangle it
        // is no corner of, unless it was closer still before.
        const double clearance = 0.05 * options.EdgeLength;
        if (keeps)
        {
          const double after = mesh.Clearance(iv, x, clearance);
          keeps = after >= clearance || after >= mesh.Clearance(iv, mesh.X[v], clearance);
          if (EditableMesh::Deferred())
          {
            return;
          }
        }
        if ((!keeps || !mesh.Displace(iv, x, improver.Turn(45.0))) && !EditableMesh::Deferred())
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
  for (size_t t = 0; t < mesh.T.size(); ++t)
  {
    const auto& f = mesh.T[t];
    bad += !mesh.Dead[t] &&
      OutsideAngles(mesh.X[f[0]], mesh.X[f[1]], mesh.X[f[2]], cosMinimum, cosMaximum);
  }
  return bad;
}

ImprovementResult ImproveMesh(EditableMesh& mesh, const ImprovementOptions& options)
{
  MeshImprover improver(mesh, options);
  for (int i = 0; i < options.Iterations; ++i)
  {
    improver.Refine();
  }
  // Each round that finds nothing to untangle ends them (the flag makes later calls free).
  for (int round = 0; round < 12; ++round)
  {
    improver.ResolveIntersections();
  }
  if (improver.Refilled)
  {
    // Filled folds have the outline's long chords: brought to size like the rest.
    for (int i = 0; i < 2; ++i)
    {
      improver.Refine();
    }
    improver.ResolveIntersections();
  }
  improver.PullTowardInput(3);
  // Repairs are local and greedy, and on a hard surface a round can leave more bad triangles
  // than it mended: the best mesh seen (fewest intersecting, then degenerate, then bad
  // triangles) is kept and is what the improvement returns.
  auto measure = [&]()
  {
    ImprovementResult r;
    r.Intersections = improver.CountIntersections();
    r.Degenerate = improver.CountDegenerate();
    r.BadTriangles = improver.CountOutside();
    return r;
  };
  ImprovementResult best = measure();
  EditableMesh kept(mesh);
  // One round of repairs; whether it beat the best mesh (then kept).
  auto repairRound = [&]()
  {
    improver.Repair();
    improver.ResolveIntersections();
    const ImprovementResult now = measure();
    if (!(now < best))
    {
      return false;
    }
    best = now;
    kept.CopyStateFrom(mesh);
    return true;
  };
  // Repairs until they stall, then a few shakes of the neighbourhoods of the triangles still
  // outside the bounds, from the best mesh, each followed by repairs; ends on the best mesh.
  // Eight shakes of 0.15 edge, then up to sixteen of 0.3: where the small ones stall, the larger
  // ones move the vertices out of reach of the spot the repairs keep coming back to (the largest
  // parts of frog organs 3 and 10 kept one triangle at 29.3 and 28.1 degrees after the small
  // shakes, none after four large ones; the breast case's lung needed more). Which mesh comes out
  // is sensitive to the search, so a larger budget is not better on every case: with 24 large
  // shakes frog organ 10 kept a triangle at 29.9 degrees.
  auto repairAll = [&]()
  {
    int stale = 0;
    for (int round = 0; round < options.RepairRounds && best.BadTriangles > 0 && stale < 8; ++round)
    {
      stale = repairRound() ? 0 : stale + 1;
      if (stale == 3 && improver.Relax < 45)
      {
        improver.Relax += 15;
        stale = 0;
      }
    }
    for (int shake = 1; shake <= 24 && best.BadTriangles > 0; ++shake)
    {
      if (best < measure())
      {
        mesh.CopyStateFrom(kept);
      }
      improver.Shake((shake <= 8 ? 0.15 : 0.3) * options.EdgeLength, static_cast<unsigned>(shake));
      for (int round = 0; round < 6 && best.BadTriangles > 0; ++round)
      {
        repairRound();
      }
    }
    if (best < measure())
    {
      mesh.CopyStateFrom(kept);
    }
  };
  repairAll();
  // Crumples the repairs could not get out of (see RefillBadClusters): filled anew, the fills
  // brought to size, then repaired; kept when that leaves a better mesh. Rounds go on while they
  // do better, up to four: a fill that meets a crumple's edge leaves the rest of it to the next
  // round. Frog organ 13's largest part at half its edge length: 319 bad triangles after the
  // repairs, 230 and 116 after two rounds, 44 after the search; 5 at the end, against 116
  // without the fills. (The same rounds after the search filled nothing there.)
  bool refilled = false;
  auto refillRounds = [&](bool bands)
  {
    for (int round = 0; round < 4 && best.BadTriangles > 0; ++round)
    {
      const ImprovementResult before = best;
      EditableMesh saved(mesh);
      if (improver.RefillBadClusters(6, bands) == 0)
      {
        return;
      }
      for (int i = 0; i < 3; ++i)
      {
        improver.Refine();
      }
      improver.Active.clear();
      improver.ResolveIntersections();
      best = measure();
      kept.CopyStateFrom(mesh);
      repairAll();
      if (!(best < before))
      {
        mesh.CopyStateFrom(saved);
        best = before;
        kept.CopyStateFrom(mesh);
        return;
      }
      refilled = true;
    }
  };
  if (options.RefillCrumples)
  {
    refillRounds(false);
  }
  // Once more with the repairs' widest turn limits: creases held some vertices back before.
  improver.Relax = 45;
  // A fin thinner than an edge whose tip no corner reaches without spoiling its star (where a
  // lobe of the fine liver meets the body, 2.8 mm off): the longest edge of the triangle nearest
  // the tip is split and the new vertex pulled, then repaired as before; kept when that leaves
  // no more bad triangles. Rounds go on while they leave fewer vertices far: a round's new
  // corners give the next one nearer corners to pull (the liver at 3 mm edges: 9 far, then 2,
  // then none; after one round it stayed 1.8 mm off). A round that gets no further is tried
  // again from where it started with the other edges of the nearest triangle allowed too (at a
  // spike thinner than an edge the longest edge's split makes a needle and is refused: the
  // benchmark's fine liver kept a spike 1.63 mm off), and kept only if that gets further.
  size_t far = improver.PullTowardInput(3);
  for (int round = 0; round < 4 && far > 0; ++round)
  {
    const ImprovementResult pulled = measure();
    EditableMesh saved(mesh);
    // One try of the round; whether it got further (fewer far, no worse a mesh).
    size_t left = far;
    auto tryRound = [&](bool anyEdge)
    {
      improver.RefusedLongestSplits = 0;
      improver.PullTowardInput(3, true, anyEdge);
      best = measure();
      kept.CopyStateFrom(mesh);
      repairAll();
      left = improver.PullTowardInput(3);
      return !(pulled < measure()) && left < far;
    };
    if (tryRound(false))
    {
      far = left;
      continue;
    }
    // As the round without the other edges ends it: back to where it started if the mesh got
    // worse, else as it is.
    if (pulled < measure())
    {
      mesh.CopyStateFrom(saved);
    }
    // The other edges make a difference only where a longest edge's split was refused: without
    // one, the retry would repeat the round step for step.
    if (improver.RefusedLongestSplits == 0)
    {
      break;
    }
    EditableMesh stalled(mesh);
    mesh.CopyStateFrom(saved);
    if (!tryRound(true))
    {
      mesh.CopyStateFrom(stalled);
      break;
    }
    far = left;
  }
  // Where bad triangles are left, the randomised search (see Search): two thousand edits for
  // each, and no fewer than ten thousand (frog organ 15's largest part took ten thousand for its
  // last nine, frog organ 1's part 56 under two thousand for its last five; with four thousand at
  // least, frog organ 15 kept one), kept when it does better. Which edits win is chaotic, so a
  // search that stalls is followed by up to two more from its best mesh, drawn from other seeds.
  for (unsigned seed = 1; seed <= 3; ++seed)
  {
    const ImprovementResult start = measure();
    if (start.BadTriangles == 0)
    {
      break;
    }
    EditableMesh saved(mesh);
    improver.Search(std::min(std::max(2000 * start.BadTriangles, 10000), 40000), seed);
    if (start < measure())
    {
      mesh.CopyStateFrom(saved);
    }
  }
  // Off the surface, where bad triangles are still left (see RepairOffSurface): passes of those
  // repairs with the surface's between them, each kept when it does better, until three in a
  // row do not; then the search again with off-surface moves among its edits. Frog organ 13
  // (189 parts, genus 181) kept 286 triangles outside the bounds before these repairs, 116 after
  // (both before the crumples' fills above).
  bool offSurface = false;
  auto repairOffSurface = [&]()
  {
    if (options.OffSurfaceReach <= 0 || measure().BadTriangles == 0)
    {
      return;
    }
    EditableMesh saved(mesh);
    ImprovementResult fewest = measure();
    const ImprovementResult start = fewest;
    // Fewer intersecting, then bad triangles, then degenerate ones, and no more degenerate than
    // at the start: a pass that mends hundreds of bad triangles and leaves one degenerate (bad
    // too) is a step on, but a triangle of no area could make a tetrahedral mesher give up.
    auto fewer = [&start](const ImprovementResult& a, const ImprovementResult& b)
    {
      return a.Degenerate <= start.Degenerate &&
        std::tie(a.Intersections, a.BadTriangles, a.Degenerate) <
        std::tie(b.Intersections, b.BadTriangles, b.Degenerate);
    };
    // The mesh is kept when it has fewer than the fewest so far, else it goes back to that mesh.
    auto keepIfFewer = [&]()
    {
      const ImprovementResult now = measure();
      const bool gained = fewer(now, fewest);
      if (gained)
      {
        fewest = now;
        saved.CopyStateFrom(mesh);
      }
      else
      {
        mesh.CopyStateFrom(saved);
      }
      return gained;
    };
    for (unsigned pass = 0, stale = 0; pass < 16 && stale < 3 && fewest.BadTriangles > 0; ++pass)
    {
      improver.RepairOffSurface(20, pass);
      for (int round = 0; round < 4; ++round)
      {
        improver.Repair();
      }
      improver.RepairOffSurface(20, pass);
      stale = keepIfFewer() ? 0 : stale + 1;
    }
    improver.SearchOffSurface = true;
    for (unsigned seed = 11; seed <= 13 && fewest.BadTriangles > 0; ++seed)
    {
      improver.Search(std::min(std::max(2000 * fewest.BadTriangles, 10000), 40000), seed);
      keepIfFewer();
    }
    improver.SearchOffSurface = false;
    offSurface = offSurface || fewer(fewest, start);
  };
  repairOffSurface();
  // The fills once more at the end, bands too, and the off-surface repairs after them (each
  // kept only when it does better). A band round a tube thinner than an edge (frog organ 13's
  // last bad triangles sat round one under 1.5 mm across) filled earlier sent the search and the
  // off-surface repairs elsewhere: its largest part ended with 19 bad triangles then, against 5
  // without bands. Filled here it kept 3, all round the tube, and the off-surface repairs after
  // the fill mended them.
  if (options.RefillCrumples && measure().BadTriangles > 0)
  {
    best = measure();
    kept.CopyStateFrom(mesh);
    refillRounds(true);
    repairOffSurface();
  }
  ImprovementResult result = measure();
  result.OffInput = improver.OffInput();
  result.OffSurface = offSurface;
  result.Refilled = refilled;
  return result;
}
}

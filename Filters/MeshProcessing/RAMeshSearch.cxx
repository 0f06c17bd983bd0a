#include "RAMeshImprover.h"

#include <random>

namespace ra
{
namespace
{
using Tuning = ImprovementTuning;
/// Rings of neighbours round the bad triangles' corners the search edits in, and how many
/// edits before that region is drawn anew (splits and collapses change its vertices).
constexpr int SearchRings = 2;
constexpr int EditsPerRegion = 400;
/// The kinds of edit, by a uniform draw: moves below MovesBelow (OffSurfaceMoves of them off
/// the surface when that is allowed), flips below FlipsBelow, splits below SplitsBelow, and
/// collapses above.
constexpr double MovesBelow = 0.6;
constexpr double OffSurfaceMoves = 0.5;
constexpr double FlipsBelow = 0.85;
constexpr double SplitsBelow = 0.93;
/// A uniform draw in [0, 1) from the generator's top 27 bits.
constexpr double TwoTo27 = 134217728.0;
}

void MeshImprover::Search(int tries, unsigned seed)
{
  std::mt19937 random(seed);
  auto uniform = [&]() { return static_cast<double>(random() >> 5) / TwoTo27; };
  EditableMesh best(Mesh);
  int fewest = CountOutside();
  std::vector<int> region, nb;
  for (int done = 0; done < tries && fewest > 0;)
  {
    // The corners of the bad triangles and two rings around them, anew every few hundred
    // edits: splits and collapses change which vertices those are.
    region.clear();
    for (int t : PoorTriangles())
    {
      if (Penalty(t) > 0)
      {
        region.insert(region.end(), Mesh.Corners(t).begin(), Mesh.Corners(t).end());
      }
    }
    for (int ring = 0; ring < SearchRings && !region.empty(); ++ring)
    {
      const size_t n = region.size();
      for (size_t i = 0; i < n; ++i)
      {
        Mesh.Neighbours(region[i], nb);
        region.insert(region.end(), nb.begin(), nb.end());
      }
      std::sort(region.begin(), region.end());
      region.erase(std::unique(region.begin(), region.end()), region.end());
    }
    if (region.empty())
    {
      break;
    }
    for (int i = 0; i < EditsPerRegion && done < tries; ++i, ++done)
    {
      const int v = region[random() % region.size()];
      if (Mesh.IsVertexDead(v) || Mesh.StarOf(v).empty())
      {
        continue;
      }
      const double temperature = SearchTemperature * (1.0 - static_cast<double>(done) / tries);
      // A Metropolis draw: a rise of d is let through with probability exp(-d / temperature).
      const double allowance = -temperature * std::log(std::max(uniform(), 1e-300));
      const double kind = uniform();
      if (kind < MovesBelow)
      {
        if (SearchOffSurface && uniform() < OffSurfaceMoves)
        {
          SearchOffSurfaceMove(v, uniform(), uniform(), uniform(), allowance, nb);
        }
        else
        {
          SearchMove(v, uniform(), uniform(), allowance, nb);
        }
      }
      else if (kind < FlipsBelow)
      {
        Mesh.Neighbours(v, nb);
        SearchFlip(v, nb[random() % nb.size()], allowance);
      }
      else
      {
        SearchSplitOrCollapse(v, kind < SplitsBelow);
      }
      const int now = CountOutside();
      if (now < fewest)
      {
        fewest = now;
        best.CopyStateFrom(Mesh);
      }
    }
  }
  if (CountOutside() > fewest)
  {
    Mesh.CopyStateFrom(best);
  }
}

void MeshImprover::SearchMove(int v, double u, double w, double allowance, std::vector<int>& nb)
{
  const double length = MeanEdge(v, nb);
  const Vec3& n = Mesh.FrameNormal(v);
  const Vec3 e1 = Normalized(Cross(n, std::abs(n.X) < 0.9 ? Vec3(1, 0, 0) : Vec3(0, 1, 0)));
  const Vec3 e2 = Cross(n, e1);
  const double angle = u * TwoPi;
  const Vec3 x = Mesh.Position(v) +
    (e1 * std::cos(angle) + e2 * std::sin(angle)) * (Tuning::SearchReach * w * length);
  const double before = StarPenalty(v);
  const Vec3 old = Mesh.Position(v), oldNormal = Mesh.FrameNormal(v);
  const int oldHint = Mesh.HintOf(v);
  if (Mesh.Move(v, x, Turn(Tuning::MoveTurn), false, true) && StarPenalty(v) > before + allowance)
  {
    Mesh.Restore(v, old, oldNormal, oldHint);
  }
}

void MeshImprover::SearchFlip(int a, int b, double allowance)
{
  int t1, c, t2, d;
  if (!Mesh.EdgeTriangles(a, b, t1, c, t2, d))
  {
    return;
  }
  const double before = Penalty(t1) + Penalty(t2);
  const double after = Penalty(Score(Mesh.Position(a), Mesh.Position(d), Mesh.Position(c))) +
    Penalty(Score(Mesh.Position(b), Mesh.Position(c), Mesh.Position(d)));
  if (after <= before + allowance)
  {
    Mesh.Flip(a, b, Turn(Tuning::FlipTurn), true);
  }
}

void MeshImprover::SearchSplitOrCollapse(int v, bool split)
{
  int worst = -1;
  double highest = 0.0;
  for (int t : Mesh.StarOf(v))
  {
    const double p = Penalty(t);
    if (p > highest)
    {
      highest = p;
      worst = t;
    }
  }
  if (worst < 0)
  {
    return;
  }
  const auto f = Mesh.Corners(worst);
  const int k = Edge(f, split);
  const int a = f[k], b = f[(k + 1) % 3];
  int t1, c, t2, d;
  if (!Mesh.EdgeTriangles(a, b, t1, c, t2, d))
  {
    return;
  }
  const Vec3 mid = (Mesh.Position(a) + Mesh.Position(b)) * 0.5;
  if (split)
  {
    // Where the new vertex lands on the surface decides its triangles: tried, and undone by
    // the collapse back (any turn allowed: the triangles it restores were there before).
    const double before = Penalty(t1) + Penalty(t2);
    const Vec3 oldA = Mesh.Position(a), oldNormal = Mesh.FrameNormal(a);
    const int oldHint = Mesh.HintOf(a);
    const int w = Mesh.Split(a, b);
    if (w >= 0 && StarPenalty(w) >= before && Mesh.Collapse(a, w, oldA, -1.0))
    {
      Mesh.Restore(a, oldA, oldNormal, oldHint);
    }
    return;
  }
  // The collapse: the stars of a and b but the two triangles on the edge, at the midpoint.
  double before = 0, after = 0;
  for (int end : { a, b })
  {
    for (int t : Mesh.StarOf(end))
    {
      const auto& g = Mesh.Corners(t);
      const bool shared = t == t1 || t == t2;
      if (end == b && shared)
      {
        continue;
      }
      before += Penalty(t);
      if (!shared)
      {
        Vec3 p[3];
        for (int i = 0; i < 3; ++i)
        {
          p[i] = g[i] == a || g[i] == b ? mid : Mesh.Position(g[i]);
        }
        after += Penalty(Score(p[0], p[1], p[2]));
      }
    }
  }
  if (after < before)
  {
    Mesh.Collapse(a, b, mid, Turn(Tuning::CollapseTurn));
  }
}
}

#include "RAMeshImprover.h"

#include "vtkSMPTools.h"

#include <numeric>

namespace ra
{
namespace
{
using Tuning = ImprovementTuning;
/// How near (in edge lengths) the mesh must come to a far input vertex for a pull to reach it.
constexpr double PullReach = 2.0;
/// An obtuse corner with this many triangles sits on a ridge: split, not moved.
constexpr size_t RidgeValence = 3;
/// A needle: its shortest edge under this share of its longest.
constexpr double NeedleRatio = 0.8;
/// How much worse a shaken vertex's star may get (in score) and still be kept.
constexpr double ShakeLoss = 0.05;
/// Directions a shake draws from, round the normal.
constexpr uint64_t ShakeDirections = 3600;
}

size_t MeshImprover::PullTowardInput(int passes, bool split, bool anyEdge)
{
  if (!Options.Input || Options.Tolerance <= 0)
  {
    return 0;
  }
  std::vector<int> far(Options.Input->size());
  std::iota(far.begin(), far.end(), 0);
  for (int pass = 0; pass < passes && !far.empty(); ++pass)
  {
    far = PullOnce(far, split, anyEdge);
    if (pass == 0)
    {
      EverFar.insert(EverFar.end(), far.begin(), far.end());
    }
  }
  return far.size();
}

std::vector<int> MeshImprover::OffInput()
{
  std::sort(EverFar.begin(), EverFar.end());
  EverFar.erase(std::unique(EverFar.begin(), EverFar.end()), EverFar.end());
  std::vector<int> off;
  for (int i : EverFar)
  {
    if (!Mesh.HasTriangleWithin((*Options.Input)[i], Options.Tolerance))
    {
      off.push_back(i);
    }
  }
  return off;
}

std::vector<int> MeshImprover::PullOnce(const std::vector<int>& candidates,
  bool split,
  bool anyEdge)
{
  std::vector<int> far;
  const double tolerance2 = Options.Tolerance * Options.Tolerance;
  // Most vertices have the mesh within the tolerance: a search that small says so cheaply, for
  // all of them at once on every core. A pull moves the mesh toward the input, so a vertex
  // found near here is still near when its turn comes.
  std::vector<char> near(candidates.size());
  vtkSMPTools::For(0,
    static_cast<vtkIdType>(candidates.size()),
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType n = begin; n < end; ++n)
      {
        const int i = candidates[n];
        Witness[i] = Mesh.TriangleWithin((*Options.Input)[i], Options.Tolerance, Witness[i]);
        near[n] = Witness[i] >= 0;
      }
    });
  for (size_t n = 0; n < candidates.size(); ++n)
  {
    const int i = candidates[n];
    const Vec3& r = (*Options.Input)[i];
    if (near[n] || Mesh.HasTriangleWithin(r, Options.Tolerance))
    {
      continue;
    }
    Vec3 closest;
    const int t = Mesh.Nearest(r, PullReach * Options.EdgeLength, closest);
    if (t < 0 || Norm2(closest - r) <= tolerance2)
    {
      continue;
    }
    far.push_back(i);
    int v = Mesh.Corners(t)[0];
    for (int k = 1; k < 3; ++k)
    {
      if (Norm2(Mesh.Position(Mesh.Corners(t)[k]) - r) < Norm2(Mesh.Position(v) - r))
      {
        v = Mesh.Corners(t)[k];
      }
    }
    const double bound = std::min(StarScore(v, Mesh.Position(v)), 1.0);
    const Vec3 old = Mesh.Position(v), oldNormal = Mesh.FrameNormal(v);
    const int oldHint = Mesh.HintOf(v);
    bool moved = false;
    for (double step : Tuning::MoveSteps)
    {
      const Vec3 x = old + (r - old) * step;
      if (StarScore(v, x) >= bound && Mesh.Move(v, x, Turn(Tuning::MoveTurn)))
      {
        if (StarScore(v, Mesh.Position(v)) >= bound)
        {
          moved = true;
          break;
        }
        Mesh.Restore(v, old, oldNormal, oldHint); // the projection made it worse
      }
    }
    if (!moved && split && !Mesh.IsDead(t))
    {
      const auto f = Mesh.Corners(t);
      const int k = Edge(f, true);
      int w = -1;
      for (int e = 0; e < (anyEdge ? 3 : 1) && w < 0; ++e)
      {
        w = Mesh.Split(f[(k + e) % 3], f[(k + e + 1) % 3]);
        RefusedLongestSplits += e == 0 && w < 0;
      }
      if (w >= 0)
      {
        const Vec3 start = Mesh.Position(w), startNormal = Mesh.FrameNormal(w);
        const int startHint = Mesh.HintOf(w);
        for (double step : Tuning::MoveSteps)
        {
          if (Mesh.Move(w, start + (r - start) * step, Turn(Tuning::MoveTurn)) &&
            StarScore(w, Mesh.Position(w)) >= 1.0)
          {
            break;
          }
          Mesh.Restore(w, start, startNormal, startHint);
        }
      }
    }
  }
  return far;
}

int MeshImprover::Repair()
{
  const std::vector<int> bad = PoorTriangles();
  std::vector<int> nb;
  for (int t : bad)
  {
    if (Mesh.IsDead(t) || Score(t) >= 1.0)
    {
      continue;
    }
    const auto f = Mesh.Corners(t);
    const auto angle = Angles(Mesh.Position(f[0]), Mesh.Position(f[1]), Mesh.Position(f[2]));
    const int big = static_cast<int>(std::max_element(angle.begin(), angle.end()) - angle.begin());
    const int small =
      static_cast<int>(std::min_element(angle.begin(), angle.end()) - angle.begin());
    // 1. Flip an edge (the one opposite the largest angle first) if that improves the pair.
    bool flipped = false;
    for (int e = 0; e < 3 && !flipped; ++e)
    {
      const int k = (big + e) % 3;
      const int a = f[(k + 1) % 3], b = f[(k + 2) % 3];
      int t1, c, t2, d;
      if (Mesh.EdgeTriangles(a, b, t1, c, t2, d))
      {
        const double old = std::min(Score(t1), Score(t2));
        const double now = std::min(Score(Mesh.Position(a), Mesh.Position(d), Mesh.Position(c)),
          Score(Mesh.Position(b), Mesh.Position(c), Mesh.Position(d)));
        flipped = now > old && Mesh.Flip(a, b, Turn(Tuning::FlipTurn));
      }
    }
    if (flipped)
    {
      continue;
    }
    // 2. Move a corner to where its star is best.
    bool moved = false;
    for (int k = 0; k < 3 && !moved; ++k)
    {
      const int v = f[k];
      const double current = StarScore(v, Mesh.Position(v));
      // Targets: the neighbours' centroid, and the apex that would make this triangle
      // equilateral over its opposite edge.
      const Vec3 centroid = TangentialCentroid(v, nb);
      const Vec3 &p = Mesh.Position(f[(k + 1) % 3]), &q = Mesh.Position(f[(k + 2) % 3]);
      const Vec3 mid = (p + q) * 0.5;
      const Vec3 n = Mesh.FrameNormal(v);
      const Vec3 across = Normalized(Cross(n, q - p));
      const Vec3 apex = mid + across * (Distance(p, q) * std::sqrt(3.0) / 2.0);
      const std::pair<Vec3, double> tries[] = { { centroid, 1.0 },
        { centroid, 0.5 },
        { centroid, 0.25 },
        { apex, 0.5 },
        { apex, 0.25 },
        { apex, 0.1 } };
      for (const auto& attempt : tries)
      {
        const Vec3 x = Mesh.Position(v) + (attempt.first - Mesh.Position(v)) * attempt.second;
        if (StarScore(v, x) > current + Tuning::Gain)
        {
          const Vec3 old = Mesh.Position(v), oldNormal = Mesh.FrameNormal(v);
          const int oldHint = Mesh.HintOf(v);
          if (Mesh.Move(v, x, Turn(Tuning::MoveTurn)) &&
            StarScore(v, Mesh.Position(v)) > current + Tuning::Gain)
          {
            moved = true;
            break;
          }
          // Projection made it worse: undo exactly.
          Mesh.Restore(v, old, oldNormal, oldHint);
        }
      }
    }
    if (moved || Mesh.IsDead(t))
    {
      continue;
    }
    // 2b. Take out a corner and fill its star's hole, when the fill is better than the star
    // (a triangle turned over, or a low-valence corner on a crease where no move is allowed).
    {
      bool removed = false;
      for (int k = 0; k < 3 && !removed; ++k)
      {
        const double before = StarScore(f[k], Mesh.Position(f[k]));
        removed = Mesh.RemoveVertex(f[k],
          Turn(Tuning::CollapseTurn),
          false,
          [&](const std::vector<std::array<Vec3, 3>>& fill)
          {
            double worst = HUGE_VAL;
            for (const auto& c : fill)
            {
              worst = std::min(worst, Score(c[0], c[1], c[2]));
            }
            return worst > before + Tuning::Gain;
          });
      }
      if (removed)
      {
        continue;
      }
    }
    // 2c. The obtuse corner has only three triangles (on a ridge, their angles there sum to
    // far more than 180 degrees): no move gives all three good angles, and a split of the
    // opposite edge, settled, spreads the corner over four.
    if (angle[big] * Degrees > 90.0 && Mesh.StarOf(f[big]).size() == RidgeValence)
    {
      const int v = Mesh.Split(f[(big + 1) % 3], f[(big + 2) % 3]);
      if (v >= 0)
      {
        Mesh.Move(v, TangentialCentroid(v, nb), Turn(Tuning::MoveTurn));
        continue;
      }
    }
    // 3. A needle: collapse its shortest edge when that leaves a better neighbourhood.
    {
      const int a = f[(small + 1) % 3], b = f[(small + 2) % 3];
      const Vec3 mid = (Mesh.Position(a) + Mesh.Position(b)) * 0.5;
      const double shortest = Distance(Mesh.Position(a), Mesh.Position(b));
      const double longest =
        Distance(Mesh.Position(f[(big + 1) % 3]), Mesh.Position(f[(big + 2) % 3]));
      if (shortest < NeedleRatio * longest && Mesh.Collapse(a, b, mid, Turn(Tuning::CollapseTurn)))
      {
        continue;
      }
    }
    // 4. A cap: split the edge opposite the largest angle.
    if (angle[big] * Degrees > Options.MaximumAngle)
    {
      const int a = f[(big + 1) % 3], b = f[(big + 2) % 3];
      const int v = Mesh.Split(a, b);
      if (v >= 0)
      {
        // Settle the new vertex among its neighbours.
        Mesh.Move(v, TangentialCentroid(v, nb), Turn(Tuning::MoveTurn));
      }
    }
  }
  return static_cast<int>(bad.size());
}

void MeshImprover::Shake(double step, unsigned seed)
{
  std::vector<int> around, nb;
  for (int t : PoorTriangles())
  {
    for (int v : Mesh.Corners(t))
    {
      around.push_back(v);
      Mesh.Neighbours(v, nb);
      around.insert(around.end(), nb.begin(), nb.end());
    }
  }
  std::sort(around.begin(), around.end());
  around.erase(std::unique(around.begin(), around.end()), around.end());
  for (int v : around)
  {
    // A direction from a hash of the vertex and the seed (the same on every run).
    uint64_t h =
      (static_cast<uint64_t>(v) + 1) * 0x9E3779B97F4A7C15ull ^ (seed * 0xBF58476D1CE4E5B9ull);
    h ^= h >> 31;
    const double angle = static_cast<double>(h % ShakeDirections) / ShakeDirections * TwoPi;
    const Vec3& n = Mesh.FrameNormal(v);
    const Vec3 u = Normalized(Cross(n, std::abs(n.X) < 0.9 ? Vec3(1, 0, 0) : Vec3(0, 1, 0)));
    const Vec3 w = Cross(n, u);
    const double before = StarScore(v, Mesh.Position(v));
    const Vec3 old = Mesh.Position(v), oldNormal = Mesh.FrameNormal(v);
    const int oldHint = Mesh.HintOf(v);
    if (Mesh.Move(v,
          Mesh.Position(v) + (u * std::cos(angle) + w * std::sin(angle)) * step,
          Turn(Tuning::MoveTurn)) &&
      StarScore(v, Mesh.Position(v)) < std::min(before, 1.0) - ShakeLoss)
    {
      Mesh.Restore(v, old, oldNormal, oldHint);
    }
  }
}
}

#include "RAMeshImprover.h"

namespace ra
{
namespace
{
using Tuning = ImprovementTuning;
/// Random offsets MoveOffSurface tries round the vertex, and as many round the best point met,
/// at these shares of its mean edge.
constexpr int OffsetsAround = 32;
constexpr double OffsetScales[] = { 0.03, 0.08, 0.15, 0.3 };
/// The better points MoveOffSurface checks, best first, before it gives up.
constexpr size_t CandidatesTried = 12;
}

double MeshImprover::NearestOther(const Vec3& p,
  int u,
  const std::vector<std::array<int, 3>>& ids,
  const std::vector<std::array<Vec3, 3>>& corners)
{
  double nearest2 = HUGE_VAL;
  for (size_t i = 0; i < ids.size(); ++i)
  {
    if (ids[i][0] != u && ids[i][1] != u && ids[i][2] != u)
    {
      double a, b, c;
      nearest2 = std::min(
        nearest2, ClosestPointOnTriangle(p, corners[i][0], corners[i][1], corners[i][2], a, b, c));
    }
  }
  return std::sqrt(nearest2);
}

bool MeshImprover::KeepsApart(int v,
  int w,
  const Vec3& x,
  const std::vector<std::array<int, 3>>& oldIds,
  const std::vector<std::array<Vec3, 3>>& oldCorners,
  const std::vector<std::array<int, 3>>& newIds,
  const std::vector<std::array<Vec3, 3>>& newCorners) const
{
  const double gap = Tuning::Clearance * Options.EdgeLength;
  const double after = Mesh.Clearance(v, x, gap, w);
  if (after < gap)
  {
    double before = Mesh.Clearance(v, Mesh.Position(v), gap, w);
    if (w >= 0)
    {
      before = std::min(before, Mesh.Clearance(w, Mesh.Position(w), gap, v));
    }
    if (after < before)
    {
      return false;
    }
  }
  for (const auto& f : newIds)
  {
    for (int u : f)
    {
      if (u == v)
      {
        continue;
      }
      const double now = NearestOther(Mesh.Position(u), u, newIds, newCorners);
      if (now < gap && now < NearestOther(Mesh.Position(u), u, oldIds, oldCorners))
      {
        return false;
      }
    }
  }
  return true;
}

bool MeshImprover::MoveKeepsApart(int v, const Vec3& x) const
{
  std::vector<std::array<int, 3>> ids;
  std::vector<std::array<Vec3, 3>> before, after;
  for (int t : Mesh.StarOf(v))
  {
    const auto& f = Mesh.Corners(t);
    ids.push_back(f);
    before.push_back({ Mesh.Position(f[0]), Mesh.Position(f[1]), Mesh.Position(f[2]) });
    after.push_back(before.back());
    for (int k = 0; k < 3; ++k)
    {
      after.back()[k] = f[k] == v ? x : after.back()[k];
    }
  }
  return KeepsApart(v, -1, x, ids, before, ids, after);
}

bool MeshImprover::CollapseKeepsApart(int a, int b, int t1, int t2, const Vec3& x) const
{
  std::vector<std::array<int, 3>> oldIds, newIds;
  std::vector<std::array<Vec3, 3>> before, after;
  for (int end : { a, b })
  {
    for (int t : Mesh.StarOf(end))
    {
      const auto& f = Mesh.Corners(t);
      if (end == b && (t == t1 || t == t2))
      {
        continue; // listed with a's star
      }
      oldIds.push_back(f);
      before.push_back({ Mesh.Position(f[0]), Mesh.Position(f[1]), Mesh.Position(f[2]) });
      if (t == t1 || t == t2)
      {
        continue;
      }
      std::array<int, 3> g = f;
      std::array<Vec3, 3> c = before.back();
      for (int k = 0; k < 3; ++k)
      {
        if (g[k] == a || g[k] == b)
        {
          g[k] = a;
          c[k] = x;
        }
      }
      newIds.push_back(g);
      after.push_back(c);
    }
  }
  return KeepsApart(a, b, x, oldIds, before, newIds, after);
}

bool MeshImprover::MoveOffSurface(int v, uint64_t salt, std::vector<int>& nb)
{
  const double length = MeanEdge(v, nb);
  Vec3 centroid;
  for (int u : nb)
  {
    centroid += Mesh.Position(u);
  }
  centroid = centroid / static_cast<double>(std::max<size_t>(nb.size(), 1));
  const double current = StarScore(v, Mesh.Position(v));
  std::vector<std::pair<double, Vec3>> better;
  Vec3 best = Mesh.Position(v);
  double bestScore = current;
  auto consider = [&](const Vec3& x)
  {
    const double s = StarScore(v, x);
    if (s > current + Tuning::Gain)
    {
      better.push_back({ s, x });
    }
    if (s > bestScore)
    {
      bestScore = s;
      best = x;
    }
  };
  for (double step : Tuning::MoveSteps)
  {
    consider(Mesh.Position(v) + (centroid - Mesh.Position(v)) * step);
  }
  // Half the offsets around the vertex, half around the best point found so far.
  uint64_t h = (static_cast<uint64_t>(v) + 1) * 0x9E3779B97F4A7C15ull ^ salt;
  for (int s = 0; s < 2 * OffsetsAround; ++s)
  {
    h ^= h >> 29;
    h *= 0x94D049BB133111EBull;
    h ^= h >> 32;
    const double z = static_cast<double>(h & 0xFFFF) / 65535.0 * 2 - 1;
    const double angle = static_cast<double>((h >> 16) & 0xFFFF) / 65535.0 * TwoPi;
    const double r = std::sqrt(std::max(0.0, 1 - z * z));
    const Vec3 direction(r * std::cos(angle), r * std::sin(angle), z);
    consider(
      (s < OffsetsAround ? Mesh.Position(v) : best) + direction * (OffsetScales[s % 4] * length));
  }
  std::sort(better.begin(),
    better.end(),
    [](const std::pair<double, Vec3>& p, const std::pair<double, Vec3>& q)
    { return p.first > q.first; });
  const double cosTurn = std::cos(OffSurfaceTurn / Degrees);
  for (size_t i = 0; i < better.size() && i < CandidatesTried; ++i)
  {
    const Vec3& x = better[i].second;
    if (Mesh.OffSurface(v, x) <= Options.OffSurfaceReach * length && MoveKeepsApart(v, x) &&
      Mesh.Displace(v, x, cosTurn))
    {
      return true;
    }
  }
  return false;
}

bool MeshImprover::CollapseOffSurface(int t)
{
  const auto f = Mesh.Corners(t);
  const int k = Edge(f, false);
  const int a = f[k], b = f[(k + 1) % 3];
  int t1, c, t2, d;
  if (!Mesh.EdgeTriangles(a, b, t1, c, t2, d))
  {
    return false;
  }
  const double before = std::min(StarScore(a, Mesh.Position(a)), StarScore(b, Mesh.Position(b)));
  Vec3 best;
  double bestScore = before;
  for (const Vec3& x :
    { (Mesh.Position(a) + Mesh.Position(b)) * 0.5, Mesh.Position(a), Mesh.Position(b) })
  {
    double worst = HUGE_VAL;
    for (int end : { a, b })
    {
      for (int s : Mesh.StarOf(end))
      {
        if (s == t1 || s == t2)
        {
          continue;
        }
        Vec3 p[3];
        for (int i = 0; i < 3; ++i)
        {
          p[i] = Mesh.Corners(s)[i] == a || Mesh.Corners(s)[i] == b
            ? x
            : Mesh.Position(Mesh.Corners(s)[i]);
        }
        worst = std::min(worst, Score(p[0], p[1], p[2]));
      }
    }
    if (worst > bestScore + Tuning::Gain)
    {
      bestScore = worst;
      best = x;
    }
  }
  return bestScore > before + Tuning::Gain && CollapseKeepsApart(a, b, t1, t2, best) &&
    Mesh.Collapse(a, b, best, std::cos(OffSurfaceTurn / Degrees), false);
}

int MeshImprover::RepairOffSurface(int rounds, unsigned seed)
{
  std::vector<int> nb;
  int edits = 0;
  for (int round = 0; round < rounds; ++round)
  {
    const uint64_t salt = (static_cast<uint64_t>(round) + 1000 * static_cast<uint64_t>(seed) + 7) *
      0xBF58476D1CE4E5B9ull;
    int done = 0;
    for (int t : PoorTriangles())
    {
      if (Mesh.IsDead(t) || Score(t) >= 1.0)
      {
        continue;
      }
      const auto f = Mesh.Corners(t);
      bool flipped = false;
      for (int k = 0; k < 3 && !flipped; ++k)
      {
        const int a = f[k], b = f[(k + 1) % 3];
        int t1, c, t2, d;
        if (Mesh.EdgeTriangles(a, b, t1, c, t2, d))
        {
          const double old = std::min(Score(t1), Score(t2));
          const double now = std::min(Score(Mesh.Position(a), Mesh.Position(d), Mesh.Position(c)),
            Score(Mesh.Position(b), Mesh.Position(c), Mesh.Position(d)));
          flipped = now > old + Tuning::Gain && Mesh.Flip(a, b, Turn(Tuning::MostTurn), true);
        }
      }
      if (flipped)
      {
        ++done;
        continue;
      }
      for (int v : f)
      {
        done += MoveOffSurface(v, salt, nb);
      }
      if (!Mesh.IsDead(t) && Score(t) < 1.0)
      {
        done += CollapseOffSurface(t);
      }
    }
    edits += done;
    if (done == 0)
    {
      break;
    }
  }
  return edits;
}

void MeshImprover::SearchOffSurfaceMove(int v,
  double u,
  double z,
  double w,
  double allowance,
  std::vector<int>& nb)
{
  const double length = MeanEdge(v, nb);
  const double angle = u * TwoPi;
  const double zz = 2 * z - 1, r = std::sqrt(std::max(0.0, 1 - zz * zz));
  const Vec3 x = Mesh.Position(v) +
    Vec3(r * std::cos(angle), r * std::sin(angle), zz) * (Tuning::SearchReach * w * length);
  if (Mesh.OffSurface(v, x) > Options.OffSurfaceReach * length || !MoveKeepsApart(v, x))
  {
    return;
  }
  const double before = StarPenalty(v);
  const Vec3 old = Mesh.Position(v);
  if (Mesh.Displace(v, x, std::cos(OffSurfaceTurn / Degrees)) &&
    StarPenalty(v) > before + allowance)
  {
    Mesh.Restore(v, old, Mesh.FrameNormal(v), Mesh.HintOf(v));
  }
}
}

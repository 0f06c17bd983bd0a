#include "RAMeshImprover.h"

#include "vtkSMPTools.h"

namespace ra
{
namespace
{
/// Past this share of the triangles edited since the last search, a whole search on every core
/// costs less than testing each edited triangle against its neighbours.
constexpr double WholeSearchShare = 0.25;
}

std::vector<std::pair<int, int>> MeshImprover::Intersections()
{
  Track();
  const size_t n = Mesh.TriangleCount();
  if (!CrossingsKnown || CrossingsEdited.size() > WholeSearchShare * n)
  {
    Crossings = SortedIntersectingPairs(
      Mesh.Positions(), Mesh.Triangles(), Options.EdgeLength, &Mesh.DeadTriangles());
    CrossingsKnown = true;
  }
  else if (!CrossingsEdited.empty())
  {
    // The pairs of edited triangles go; each live edited triangle is tested again against every
    // live one listed where its box is (a pair of two edited ones once, from the later).
    std::sort(CrossingsEdited.begin(), CrossingsEdited.end());
    CrossingsEdited.erase(
      std::unique(CrossingsEdited.begin(), CrossingsEdited.end()), CrossingsEdited.end());
    CrossingsEdited.erase(
      std::lower_bound(CrossingsEdited.begin(), CrossingsEdited.end(), static_cast<int>(n)),
      CrossingsEdited.end());
    std::vector<char> edited(n, 0);
    for (int t : CrossingsEdited)
    {
      edited[t] = 1;
    }
    Crossings.erase(
      std::remove_if(Crossings.begin(),
        Crossings.end(),
        [&](const IntersectingPair& x)
        { return static_cast<size_t>(x.Later) >= n || edited[x.Later] || edited[x.Earlier]; }),
      Crossings.end());
    auto corners = [&](int t) -> std::array<Vec3, 3>
    {
      const auto& f = Mesh.Corners(t);
      return { Mesh.Position(f[0]), Mesh.Position(f[1]), Mesh.Position(f[2]) };
    };
    std::vector<int> met(n, -1);
    for (int t : CrossingsEdited)
    {
      if (Mesh.IsDead(t))
      {
        continue;
      }
      const std::array<Vec3, 3> p = corners(t);
      const Box box = TriangleBox(p);
      const TrianglePlane plane = PlaneOf(p);
      Mesh.ForEachTriangleListed(box,
        [&](int g)
        {
          if (g == t || met[g] == t || (edited[g] && g > t))
          {
            return;
          }
          met[g] = t;
          const std::array<Vec3, 3> q = corners(g);
          const Box other = TriangleBox(q);
          // The whole search tests the earlier triangle first.
          const bool first = t < g;
          if (box.Overlaps(other) &&
            (first ? TrianglesIntersect(Mesh.Corners(t), p, plane, Mesh.Corners(g), q, PlaneOf(q))
                   : TrianglesIntersect(Mesh.Corners(g), q, PlaneOf(q), Mesh.Corners(t), p, plane)))
          {
            Crossings.push_back(KeyedPair(t, g, box, other, Options.EdgeLength));
          }
        });
    }
    std::sort(Crossings.begin(), Crossings.end());
  }
  CrossingsEdited.clear();
  std::vector<std::pair<int, int>> pairs;
  pairs.reserve(Crossings.size());
  for (const IntersectingPair& x : Crossings)
  {
    pairs.push_back({ x.Later, x.Earlier });
  }
  return pairs;
}

int MeshImprover::CountIntersections()
{
  if (Untangled)
  {
    return 0;
  }
  const int n = static_cast<int>(Intersections().size());
  Untangled = n == 0;
  return n;
}

int MeshImprover::Edge(const std::array<int, 3>& f, bool longest) const
{
  int k = 0;
  for (int e = 1; e < 3; ++e)
  {
    const double here = Norm2(Mesh.Position(f[e]) - Mesh.Position(f[(e + 1) % 3]));
    const double best = Norm2(Mesh.Position(f[k]) - Mesh.Position(f[(k + 1) % 3]));
    if (longest ? here > best : here < best)
    {
      k = e;
    }
  }
  return k;
}

Vec3 MeshImprover::TangentialCentroid(int v, std::vector<int>& nb) const
{
  Mesh.Neighbours(v, nb);
  Vec3 c;
  for (int u : nb)
  {
    c += Mesh.Position(u);
  }
  c = c / static_cast<double>(std::max<size_t>(nb.size(), 1));
  const Vec3 d = c - Mesh.Position(v);
  const Vec3& n = Mesh.FrameNormal(v);
  return Mesh.Position(v) + d - n * Dot(d, n);
}

double MeshImprover::MeanEdge(int v, std::vector<int>& nb) const
{
  Mesh.Neighbours(v, nb);
  double length = 0;
  for (int u : nb)
  {
    length += Distance(Mesh.Position(u), Mesh.Position(v));
  }
  return length / static_cast<double>(std::max<size_t>(nb.size(), 1));
}

unsigned char MeshImprover::Classify(int t) const
{
  if (Mesh.IsDead(t))
  {
    return 0;
  }
  const auto& f = Mesh.Corners(t);
  const Vec3 &a = Mesh.Position(f[0]), &b = Mesh.Position(f[1]), &c = Mesh.Position(f[2]);
  return (Score(t) < 1.0 ? Poor : 0) |
    (OutsideAngles(a, b, c, CosDegenerate[0], CosDegenerate[1]) ? Degenerate : 0) |
    (OutsideAngles(a, b, c, CosBounds[0], CosBounds[1]) ? Outside : 0);
}

void MeshImprover::Track()
{
  if (Mesh.EditedEverything())
  {
    CrossingsKnown = false;
    CrossingsEdited.clear();
    Flags.assign(Mesh.TriangleCount(), 0);
    vtkSMPTools::For(0,
      static_cast<vtkIdType>(Mesh.TriangleCount()),
      [&](vtkIdType begin, vtkIdType end)
      {
        for (vtkIdType t = begin; t < end; ++t)
        {
          Flags[t] = Classify(static_cast<int>(t));
        }
      });
    Count = {};
    Listed.clear();
    for (size_t t = 0; t < Flags.size(); ++t)
    {
      if (Flags[t])
      {
        Listed.push_back(static_cast<int>(t));
        for (int k = 0; k < 3; ++k)
        {
          Count[k] += (Flags[t] >> k) & 1;
        }
      }
    }
    Mesh.ClearEditLog();
    return;
  }
  if (Flags.size() > Mesh.TriangleCount())
  {
    // Cut back to a copy with fewer triangles: those past its end go, and their bits.
    for (size_t t = Mesh.TriangleCount(); t < Flags.size(); ++t)
    {
      for (int k = 0; k < 3; ++k)
      {
        Count[k] -= (Flags[t] >> k) & 1;
      }
    }
    const int end = static_cast<int>(Mesh.TriangleCount());
    Listed.erase(std::remove_if(Listed.begin(), Listed.end(), [end](int t) { return t >= end; }),
      Listed.end());
  }
  Flags.resize(Mesh.TriangleCount(), 0);
  if (CrossingsKnown)
  {
    CrossingsEdited.insert(CrossingsEdited.end(), Mesh.EditLog().begin(), Mesh.EditLog().end());
    CrossingsKnown = CrossingsEdited.size() <= Mesh.TriangleCount(); // else search it all again
  }
  for (int t : Mesh.EditLog())
  {
    if (static_cast<size_t>(t) >= Mesh.TriangleCount())
    {
      continue;
    }
    const unsigned char now = Classify(t), was = Flags[t];
    if (now == was)
    {
      continue;
    }
    for (int k = 0; k < 3; ++k)
    {
      Count[k] += ((now >> k) & 1) - ((was >> k) & 1);
    }
    if (!was)
    {
      Listed.push_back(t); // one that went clear stays listed until PoorTriangles drops it
    }
    Flags[t] = now;
  }
  Mesh.ClearEditLog();
}

std::vector<int> MeshImprover::PoorTriangles()
{
  Track();
  std::sort(Listed.begin(), Listed.end());
  Listed.erase(std::unique(Listed.begin(), Listed.end()), Listed.end());
  Listed.erase(
    std::remove_if(Listed.begin(), Listed.end(), [&](int t) { return !Flags[t]; }), Listed.end());
  std::vector<int> poor;
  std::copy_if(
    Listed.begin(), Listed.end(), std::back_inserter(poor), [&](int t) { return Flags[t] & Poor; });
  return poor;
}

int MeshImprover::CountDegenerate()
{
  Track();
  return Count[1];
}

int MeshImprover::CountOutside()
{
  Track();
  return Count[2];
}
}

#include "RAMeshImprover.h"

#include <iterator>
#include <map>
#include <numeric>
#include <unordered_map>

namespace ra
{
namespace
{
using Tuning = ImprovementTuning;
/// Shares of the way to the neighbours' centroid an untangling move tries: toward it, then
/// away, which separates a pair the centroid lies between.
constexpr double UntangleSteps[] = { 1.0, 0.5, 0.25, -0.5 };
/// Rings round a tangled triangle a fill may take in (a fold wider than one star).
constexpr int UntangleRings = 3;
}

void MeshImprover::SplitLong()
{
  auto tooLong = [&](int a, int b)
  {
    return Norm2(Mesh.Position(a) - Mesh.Position(b)) >
      std::pow(Tuning::SplitAbove * Size(a, b), 2);
  };
  std::vector<std::pair<int, int>> edges;
  ForEachEdge(
    [&](int a, int b)
    {
      if (tooLong(a, b))
      {
        edges.push_back({ a, b });
      }
    });
  for (const auto& e : edges)
  {
    if (tooLong(e.first, e.second))
    {
      Mesh.Split(e.first, e.second);
    }
  }
}

void MeshImprover::CollapseShort()
{
  auto tooShort = [&](int a, int b)
  {
    return Norm2(Mesh.Position(a) - Mesh.Position(b)) <
      std::pow(Tuning::CollapseBelow * Size(a, b), 2);
  };
  std::vector<std::pair<int, int>> edges;
  ForEachEdge(
    [&](int a, int b)
    {
      if (tooShort(a, b))
      {
        edges.push_back({ a, b });
      }
    });
  std::vector<int> nb;
  for (const auto& e : edges)
  {
    const int a = e.first, b = e.second;
    if (Mesh.IsVertexDead(a) || Mesh.IsVertexDead(b) || !tooShort(a, b))
    {
      continue;
    }
    const Vec3 mid = (Mesh.Position(a) + Mesh.Position(b)) * 0.5;
    bool tooLong = false;
    for (int v : { a, b })
    {
      Mesh.Neighbours(v, nb);
      for (int u : nb)
      {
        tooLong =
          tooLong || Norm2(Mesh.Position(u) - mid) > std::pow(Tuning::SplitAbove * Size(u, v), 2);
      }
    }
    if (!tooLong)
    {
      Mesh.Collapse(a, b, mid, std::cos(Tuning::RefineCollapseTurn / Degrees));
    }
  }
}

void MeshImprover::FlipForValence()
{
  std::vector<std::pair<int, int>> edges;
  ForEachEdge([&](int a, int b) { edges.push_back({ a, b }); });
  for (const auto& e : edges)
  {
    const int a = e.first, b = e.second;
    int t1, c, t2, d;
    if (Mesh.IsVertexDead(a) || Mesh.IsVertexDead(b) || !Mesh.EdgeTriangles(a, b, t1, c, t2, d))
    {
      continue;
    }
    auto dev = [](int v) { return std::abs(v - Tuning::RegularValence); };
    const int before = dev(Valence(a)) + dev(Valence(b)) + dev(Valence(c)) + dev(Valence(d));
    const int after =
      dev(Valence(a) - 1) + dev(Valence(b) - 1) + dev(Valence(c) + 1) + dev(Valence(d) + 1);
    if (after >= before)
    {
      continue;
    }
    const double old = std::min(Score(t1), Score(t2));
    const double now = std::min(Score(Mesh.Position(a), Mesh.Position(d), Mesh.Position(c)),
      Score(Mesh.Position(b), Mesh.Position(c), Mesh.Position(d)));
    if (now >= std::min(old, 1.0))
    {
      Mesh.Flip(a, b, std::cos(Tuning::RefineFlipTurn / Degrees));
    }
  }
}

void MeshImprover::Smooth()
{
  Mesh.ForEachVertexInBlocks(
    [this](int v)
    {
      if (!IsActive(v))
      {
        return;
      }
      thread_local std::vector<int> nb;
      Mesh.Move(v, TangentialCentroid(v, nb), std::cos(Tuning::MoveTurn / Degrees));
    });
}

void MeshImprover::Refine()
{
  SplitLong();
  CollapseShort();
  FlipForValence();
  Smooth();
}

void MeshImprover::ResolveIntersections()
{
  // Every edit keeps the mesh clear, so once a scan finds nothing none is needed again.
  if (Untangled)
  {
    return;
  }
  const auto pairs = Intersections();
  Untangled = pairs.empty();
  std::vector<int> nb;
  for (const auto& pair : pairs)
  {
    bool done = false;
    for (int t : { pair.first, pair.second })
    {
      for (int k = 0; k < 3 && !done && !Mesh.IsDead(t); ++k)
      {
        const int v = Mesh.Corners(t)[k];
        const Vec3 target = TangentialCentroid(v, nb);
        for (double step : UntangleSteps)
        {
          if (Mesh.Move(v,
                Mesh.Position(v) + (target - Mesh.Position(v)) * step,
                std::cos(Tuning::UntangleTurn / Degrees),
                true))
          {
            done = true;
            break;
          }
        }
      }
    }
    for (int t : { pair.first, pair.second })
    {
      if (done || Mesh.IsDead(t))
      {
        continue;
      }
      const auto f = Mesh.Corners(t);
      const int k = Edge(f, false);
      const int a = f[k], b = f[(k + 1) % 3];
      done = Mesh.Collapse(a,
        b,
        (Mesh.Position(a) + Mesh.Position(b)) * 0.5,
        std::cos(Tuning::UntangleTurn / Degrees));
    }
    // A fold where fronts were forced shut: take out a corner and fill its star's hole flat.
    for (int t : { pair.first, pair.second })
    {
      for (int k = 0; k < 3 && !done && !Mesh.IsDead(t); ++k)
      {
        done =
          Mesh.RemoveVertex(Mesh.Corners(t)[k], std::cos(Tuning::UntangleTurn / Degrees), true);
      }
    }
    // Where two sheets of the surface come closer than the triangles' sagitta, no move along
    // the sheets separates them: smaller triangles, on the virtual geometry, do.
    for (int t : { pair.first, pair.second })
    {
      if (done || Mesh.IsDead(t))
      {
        continue;
      }
      const auto f = Mesh.Corners(t);
      const int k = Edge(f, true);
      done = Mesh.Split(f[k], f[(k + 1) % 3], true) >= 0;
    }
    // A fold wider than one star (a front closed over itself): the triangles within one to
    // three rings of a triangle of the pair, filled anew.
    for (int t : { pair.first, pair.second })
    {
      std::vector<int> region = { t };
      for (int ring = 0; ring < UntangleRings && !done && !Mesh.IsDead(t); ++ring)
      {
        region = Mesh.Grown(region);
        done = Mesh.RetriangulateRegion(region, std::cos(Tuning::UntangleTurn / Degrees), true);
        Refilled = Refilled || done;
      }
    }
  }
}

int MeshImprover::RefillBadClusters(int rings, bool bands)
{
  constexpr size_t MaxFill = 2000; // triangles in a region filled anew
  Track();
  std::vector<int> bad;
  std::copy_if(Listed.begin(),
    Listed.end(),
    std::back_inserter(bad),
    [&](int t) { return !Mesh.IsDead(t) && (Flags[t] & Outside); });
  std::sort(bad.begin(), bad.end());
  bad.erase(std::unique(bad.begin(), bad.end()), bad.end());
  // Clusters: union-find over the bad triangles, joined where they share a corner.
  std::vector<int> parent(bad.size());
  std::iota(parent.begin(), parent.end(), 0);
  auto root = [&](int i)
  {
    while (parent[i] != i)
    {
      i = parent[i] = parent[parent[i]];
    }
    return i;
  };
  std::unordered_map<int, int> firstAt; // vertex -> a bad triangle's position in bad
  for (int i = 0; i < static_cast<int>(bad.size()); ++i)
  {
    for (int v : Mesh.Corners(bad[i]))
    {
      const auto found = firstAt.emplace(v, i);
      if (!found.second)
      {
        parent[root(i)] = root(found.first->second);
      }
    }
  }
  std::map<int, std::vector<int>> clusters;
  for (int i = 0; i < static_cast<int>(bad.size()); ++i)
  {
    clusters[root(i)].push_back(bad[i]);
  }
  Active.assign(Mesh.VertexCount(), 0);
  int fills = 0;
  std::vector<int> nb;
  for (const auto& cluster : clusters)
  {
    std::vector<int> region = cluster.second;
    for (int ring = 1; ring <= rings; ++ring)
    {
      if (std::any_of(region.begin(), region.end(), [&](int t) { return Mesh.IsDead(t); }))
      {
        break; // an earlier cluster's fill took some of it
      }
      region = Mesh.Grown(region);
      std::vector<int> corners;
      // The corners of the region filled, whose neighbourhoods the refinement brings to size.
      auto fill = [&](const std::vector<int>& what)
      {
        corners.clear();
        for (int t : what)
        {
          corners.insert(corners.end(), Mesh.Corners(t).begin(), Mesh.Corners(t).end());
        }
        return Mesh.RetriangulateRegion(
          what, std::cos(Tuning::UntangleTurn / Degrees), false, MaxFill, bands);
      };
      // A region that touches itself (its outline passes a vertex twice) is no disk to fill;
      // with its pinches taken in it may be one. Only where the region as grown is refused:
      // taking them in everywhere changes fills that work.
      bool filled = fill(region);
      if (!filled)
      {
        const std::vector<int> unpinched = Mesh.Unpinched(region, MaxFill);
        filled = unpinched.size() > region.size() && fill(unpinched);
      }
      if (!filled)
      {
        continue;
      }
      ++fills;
      for (int v : corners)
      {
        if (!Mesh.IsVertexDead(v))
        {
          Active[v] = 1;
          Mesh.Neighbours(v, nb);
          for (int u : nb)
          {
            Active[u] = 1;
          }
        }
      }
      break;
    }
  }
  if (fills == 0)
  {
    Active.clear();
  }
  return fills;
}
}

#include "RAMeshImprovement.h"

#include "vtkSMPTools.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <iterator>
#include <map>
#include <numeric>
#include <random>
#include <unordered_map>

namespace ra
{
namespace
{
constexpr double Degrees = 180.0 / M_PI;

/// A triangle's squared sides (side k opposite corner k) and its extreme corners: the smallest
/// angle lies opposite the shortest side and the largest opposite the longest (law of sines), so
/// the angle checks need only those two corners.
struct Sides
{
  const Vec3* P[3];
  double Squared[3];
  int Shortest, Longest;
  Sides(const Vec3& a, const Vec3& b, const Vec3& c)
    : P{ &a, &b, &c }
  {
    for (int k = 0; k < 3; ++k)
    {
      Squared[k] = Norm2(*P[(k + 2) % 3] - *P[(k + 1) % 3]);
    }
    Shortest = static_cast<int>(std::min_element(Squared, Squared + 3) - Squared);
    Longest = static_cast<int>(std::max_element(Squared, Squared + 3) - Squared);
  }
  /// The dot product of the two sides leaving corner k.
  double DotAt(int k) const { return Dot(*P[(k + 1) % 3] - *P[k], *P[(k + 2) % 3] - *P[k]); }
};

/// Smallest and largest angle of a triangle, degrees. The cross product of any two sides is
/// twice the area: two arctangents and one cross product instead of three of each. The
/// improvement scores every candidate move by this, so it is its hottest arithmetic.
std::pair<double, double> AngleRange(const Vec3& a, const Vec3& b, const Vec3& c)
{
  const Sides s(a, b, c);
  const double area2 = Norm(Cross(b - a, c - a));
  const double smallest = std::atan2(area2, s.DotAt(s.Shortest));
  const double largest = s.Longest == s.Shortest ? smallest : std::atan2(area2, s.DotAt(s.Longest));
  return { Degrees * std::min(smallest, largest), Degrees * std::max(smallest, largest) };
}

/// Is triangle abc outside the angle bounds whose cosines are \a cosMinimum and \a cosMaximum?
/// Cosines, no arctangent: only the corner opposite the shortest side can be below the bounds
/// and only the one opposite the longest above them. A side of length zero leaves a corner
/// without an angle: degenerate, so outside.
bool OutsideAngles(const Vec3& a,
  const Vec3& b,
  const Vec3& c,
  double cosMinimum,
  double cosMaximum)
{
  const Sides s(a, b, c);
  auto cosineAt = [&](int k)
  { return s.DotAt(k) / std::sqrt(s.Squared[(k + 1) % 3] * s.Squared[(k + 2) % 3]); };
  return s.Squared[s.Shortest] == 0 || Norm2(Cross(b - a, c - a)) == 0 ||
    cosineAt(s.Shortest) > cosMinimum || cosineAt(s.Longest) < cosMaximum;
}

class Improver
{
public:
  Improver(EditableMesh& mesh, const ImprovementOptions& o)
    : M(mesh)
    , O(o)
    , Untangled(o.StartsClear)
  {
    if (o.Input)
    {
      Witness.assign(o.Input->size(), -1);
    }
  }

  /// >= 1 when the triangle is within the bounds; lower is worse.
  double Score(const Vec3& a, const Vec3& b, const Vec3& c) const
  {
    const auto r = AngleRange(a, b, c);
    return std::min(r.first / O.MinimumAngle, (180.0 - r.second) / (180.0 - O.MaximumAngle));
  }
  double Score(int t) const
  {
    const auto& f = M.T[t];
    // A triangle facing away from the surface is the worst there is.
    if (!M.Faces(M.X[f[0]], M.X[f[1]], M.X[f[2]], f[0], f[1], f[2], 0.0))
    {
      return -1.0;
    }
    return Score(M.X[f[0]], M.X[f[1]], M.X[f[2]]);
  }

  /// Worst score of v's star with v at x.
  double StarScore(int v, const Vec3& x) const
  {
    double worst = HUGE_VAL;
    for (int t : M.Star[v])
    {
      Vec3 c[3] = { M.X[M.T[t][0]], M.X[M.T[t][1]], M.X[M.T[t][2]] };
      for (int k = 0; k < 3; ++k)
      {
        if (M.T[t][k] == v)
        {
          c[k] = x;
        }
      }
      worst = std::min(worst, Score(c[0], c[1], c[2]));
    }
    return worst;
  }

  /// Whether the refinement may edit at v: everywhere, unless Active lists where (vertices made
  /// after it was set count as listed).
  bool IsActive(int v) const
  {
    return Active.empty() || static_cast<size_t>(v) >= Active.size() || Active[v];
  }

  /// Calls f(a, b) once for each live edge with an active end.
  template<typename F>
  void ForEachEdge(F&& f)
  {
    const size_t n = M.T.size();
    for (size_t t = 0; t < n; ++t)
    {
      if (M.Dead[t])
      {
        continue;
      }
      for (int k = 0; k < 3; ++k)
      {
        const int a = M.T[t][k], b = M.T[t][(k + 1) % 3];
        if (a < b && (IsActive(a) || IsActive(b)))
        {
          f(a, b);
        }
        if (M.Dead[t])
        {
          break;
        }
      }
    }
  }

  /// The edge length asked for edge ab.
  double Size(int a, int b) const
  {
    return O.Sizing ? 0.5 * (O.Sizing->At(M.Hint[a]) + O.Sizing->At(M.Hint[b])) : O.EdgeLength;
  }

  void SplitLong()
  {
    auto tooLong = [&](int a, int b)
    { return Norm2(M.X[a] - M.X[b]) > std::pow(4.0 / 3.0 * Size(a, b), 2); };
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
        M.Split(e.first, e.second);
      }
    }
  }

  void CollapseShort()
  {
    auto tooShort = [&](int a, int b)
    { return Norm2(M.X[a] - M.X[b]) < std::pow(0.8 * Size(a, b), 2); };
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
      if (M.VertexDead[a] || M.VertexDead[b] || !tooShort(a, b))
      {
        continue;
      }
      const Vec3 mid = (M.X[a] + M.X[b]) * 0.5;
      bool tooLong = false;
      for (int v : { a, b })
      {
        M.Neighbours(v, nb);
        for (int u : nb)
        {
          tooLong = tooLong || Norm2(M.X[u] - mid) > std::pow(4.0 / 3.0 * Size(u, v), 2);
        }
      }
      if (!tooLong)
      {
        M.Collapse(a, b, mid, std::cos(30.0 / Degrees));
      }
    }
  }

  int Valence(int v) const { return static_cast<int>(M.Star[v].size()); }

  void FlipForValence()
  {
    std::vector<std::pair<int, int>> edges;
    ForEachEdge([&](int a, int b) { edges.push_back({ a, b }); });
    for (const auto& e : edges)
    {
      const int a = e.first, b = e.second;
      int t1, c, t2, d;
      if (M.VertexDead[a] || M.VertexDead[b] || !M.EdgeTriangles(a, b, t1, c, t2, d))
      {
        continue;
      }
      auto dev = [](int v) { return std::abs(v - 6); };
      const int before = dev(Valence(a)) + dev(Valence(b)) + dev(Valence(c)) + dev(Valence(d));
      const int after =
        dev(Valence(a) - 1) + dev(Valence(b) - 1) + dev(Valence(c) + 1) + dev(Valence(d) + 1);
      if (after >= before)
      {
        continue;
      }
      const double old = std::min(Score(t1), Score(t2));
      const double now = std::min(Score(M.X[a], M.X[d], M.X[c]), Score(M.X[b], M.X[c], M.X[d]));
      if (now >= std::min(old, 1.0))
      {
        M.Flip(a, b, std::cos(20.0 / Degrees));
      }
    }
  }

  Vec3 TangentialCentroid(int v, std::vector<int>& nb) const
  {
    M.Neighbours(v, nb);
    Vec3 c;
    for (int u : nb)
    {
      c += M.X[u];
    }
    c = c / static_cast<double>(std::max<size_t>(nb.size(), 1));
    const Vec3 d = c - M.X[v];
    const Vec3& n = M.Normal[v];
    return M.X[v] + d - n * Dot(d, n);
  }

  /// Each vertex toward its neighbours' centroid in the tangent plane, on every core
  /// (EditableMesh::ForEachVertexInBlocks: the vertices go block by block, not in index order).
  void Smooth()
  {
    M.ForEachVertexInBlocks(
      [this](int v)
      {
        if (!IsActive(v))
        {
          return;
        }
        thread_local std::vector<int> nb;
        M.Move(v, TangentialCentroid(v, nb), std::cos(45.0 / Degrees));
      });
  }

  /// Pairs of live triangles that cut through each other.
  std::vector<std::pair<int, int>> Intersections() const
  {
    return IntersectingPairs(M.X, M.T, O.EdgeLength, &M.Dead);
  }

  /// The edge (f[k], f[k + 1]) of triangle f that is the longest, or the shortest.
  int Edge(const std::array<int, 3>& f, bool longest) const
  {
    int k = 0;
    for (int e = 1; e < 3; ++e)
    {
      const double here = Norm2(M.X[f[e]] - M.X[f[(e + 1) % 3]]);
      const double best = Norm2(M.X[f[k]] - M.X[f[(k + 1) % 3]]);
      if (longest ? here > best : here < best)
      {
        k = e;
      }
    }
    return k;
  }

  /// Moves apart triangles that cut through each other (where the fronts met): their corners
  /// toward their neighbours' centroid, else their shortest edges collapsed. Every edit is
  /// checked to leave the stars clear, so one that succeeds has separated the pair there.
  void ResolveIntersections()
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
        for (int k = 0; k < 3 && !done && !M.Dead[t]; ++k)
        {
          const int v = M.T[t][k];
          const Vec3 target = TangentialCentroid(v, nb);
          for (double step : { 1.0, 0.5, 0.25, -0.5 })
          {
            if (M.Move(v, M.X[v] + (target - M.X[v]) * step, std::cos(60.0 / Degrees), true))
            {
              done = true;
              break;
            }
          }
        }
      }
      for (int t : { pair.first, pair.second })
      {
        if (done || M.Dead[t])
        {
          continue;
        }
        const auto f = M.T[t];
        const int k = Edge(f, false);
        const int a = f[k], b = f[(k + 1) % 3];
        done = M.Collapse(a, b, (M.X[a] + M.X[b]) * 0.5, std::cos(60.0 / Degrees));
      }
      // A fold where fronts were forced shut: take out a corner and fill its star's hole flat.
      for (int t : { pair.first, pair.second })
      {
        for (int k = 0; k < 3 && !done && !M.Dead[t]; ++k)
        {
          done = M.RemoveVertex(M.T[t][k], std::cos(60.0 / Degrees), true);
        }
      }
      // Where two sheets of the surface come closer than the triangles' sagitta, no move along
      // the sheets separates them: smaller triangles, on the virtual geometry, do.
      for (int t : { pair.first, pair.second })
      {
        if (done || M.Dead[t])
        {
          continue;
        }
        const auto f = M.T[t];
        const int k = Edge(f, true);
        done = M.Split(f[k], f[(k + 1) % 3], true) >= 0;
      }
      // A fold wider than one star (a front closed over itself): the triangles within one to
      // three rings of a triangle of the pair, filled anew.
      for (int t : { pair.first, pair.second })
      {
        std::vector<int> region = { t };
        for (int ring = 0; ring < 3 && !done && !M.Dead[t]; ++ring)
        {
          region = M.Grown(region);
          done = M.RetriangulateRegion(region, std::cos(60.0 / Degrees), true);
          Refilled = Refilled || done;
        }
      }
    }
  }

  /// Crumples: where fronts closed over a fold of their own, a patch of tiny triangles turned
  /// every way (on frog organ 13's largest part, 135 triangles with 0.01 to 0.8 mm edges in a
  /// 2.4 mm mesh, a third of them facing against the surface), and no edit of one or two
  /// triangles gets out of it. Each cluster of triangles outside the bounds (joined at corners),
  /// grown by one to \a rings rings of neighbours until it fills, is filled anew flat across the
  /// surface (EditableMesh::RetriangulateRegion), or with \a bands, where it is a band round a
  /// tube, by stitching its two outlines. The vertices left round the fills, and their
  /// neighbours, become the Active ones for the refinement that brings the fill's long edges to
  /// size. Returns how many clusters were filled.
  int RefillBadClusters(int rings, bool bands)
  {
    constexpr size_t MaxFill = 2000; // triangles in a region filled anew
    Track();
    std::vector<int> bad;
    std::copy_if(Listed.begin(),
      Listed.end(),
      std::back_inserter(bad),
      [&](int t) { return !M.Dead[t] && (Flags[t] & Outside); });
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
      for (int v : M.T[bad[i]])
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
    Active.assign(M.X.size(), 0);
    int fills = 0;
    std::vector<int> nb;
    for (const auto& cluster : clusters)
    {
      std::vector<int> region = cluster.second;
      for (int ring = 1; ring <= rings; ++ring)
      {
        if (std::any_of(region.begin(), region.end(), [&](int t) { return M.Dead[t]; }))
        {
          break; // an earlier cluster's fill took some of it
        }
        region = M.Grown(region);
        std::vector<int> corners;
        // The corners of the region filled, whose neighbourhoods the refinement brings to size.
        auto fill = [&](const std::vector<int>& what)
        {
          corners.clear();
          for (int t : what)
          {
            corners.insert(corners.end(), M.T[t].begin(), M.T[t].end());
          }
          return M.RetriangulateRegion(what, std::cos(60.0 / Degrees), false, MaxFill, bands);
        };
        // A region that touches itself is no disk to fill; with its pinches taken in it may be
        // one (frog organ 13 at 3 mm slices kept 19 triangles in a crumple on a wafer 0.4 mm
        // thick, whose grown regions' outlines all passed a vertex twice; none with this). Only
        // where the region as grown is refused: taken in everywhere, the pinches changed which
        // fills the 1.5 mm frog organ 13 got, and its model kept 11 bad triangles, against none.
        bool filled = fill(region);
        if (!filled)
        {
          const std::vector<int> unpinched = M.Unpinched(region, MaxFill);
          filled = unpinched.size() > region.size() && fill(unpinched);
        }
        if (!filled)
        {
          continue;
        }
        ++fills;
        for (int v : corners)
        {
          if (!M.VertexDead[v])
          {
            Active[v] = 1;
            M.Neighbours(v, nb);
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

  /// One round of the size, valence and smoothing edits that follow the front.
  void Refine()
  {
    SplitLong();
    CollapseShort();
    FlipForValence();
    Smooth();
  }

  /// Pairs of triangles still cutting through each other (none, without a scan, once a scan
  /// found none: every edit keeps a clear mesh clear).
  int CountIntersections()
  {
    if (Untangled)
    {
      return 0;
    }
    const int n = static_cast<int>(Intersections().size());
    Untangled = n == 0;
    return n;
  }

  /// Pulls the mesh onto the input's vertices that lie farther than Tolerance from it, in up to
  /// \a passes passes (a pulled vertex can leave a neighbour the nearest to another far vertex).
  /// Passes after the first look again only at the vertices that were far: the pulls move the
  /// mesh toward the input, so a vertex within the tolerance stays there. With \a split, a far
  /// vertex that no corner can reach gets a new one (see PullOnce, and \a anyEdge there).
  /// Returns how many vertices the last pass found far.
  size_t PullTowardInput(int passes, bool split = false, bool anyEdge = false)
  {
    if (!O.Input || O.Tolerance <= 0)
    {
      return 0;
    }
    std::vector<int> far(O.Input->size());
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

  /// The input vertices the mesh is now farther than the tolerance from, of those any pull
  /// found far (the meshes a round gave up on included).
  std::vector<int> OffInput()
  {
    std::sort(EverFar.begin(), EverFar.end());
    EverFar.erase(std::unique(EverFar.begin(), EverFar.end()), EverFar.end());
    std::vector<int> off;
    for (int i : EverFar)
    {
      if (!M.HasTriangleWithin((*O.Input)[i], O.Tolerance))
      {
        off.push_back(i);
      }
    }
    return off;
  }
  std::vector<int> EverFar; ///< input vertices a first pull pass found far, with repeats

  /// One pass of PullTowardInput over the input vertices \a candidates (thin features the target
  /// length cuts across): the nearest corner of the nearest triangle moves onto the vertex, or
  /// half or a quarter of the way, when its star stays as well shaped as it was (or within the
  /// bounds). Where none can and \a split is set, the triangle's longest edge (with \a anyEdge,
  /// the longest whose split is allowed) is split and the new vertex moved so, when its star
  /// stays within the bounds (else it stays where the split put it, for the repairs). Returns
  /// the vertices that were too far.
  std::vector<int> PullOnce(const std::vector<int>& candidates, bool split, bool anyEdge)
  {
    std::vector<int> far;
    const double tolerance2 = O.Tolerance * O.Tolerance;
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
          Witness[i] = M.TriangleWithin((*O.Input)[i], O.Tolerance, Witness[i]);
          near[n] = Witness[i] >= 0;
        }
      });
    for (size_t n = 0; n < candidates.size(); ++n)
    {
      const int i = candidates[n];
      const Vec3& r = (*O.Input)[i];
      if (near[n] || M.HasTriangleWithin(r, O.Tolerance))
      {
        continue;
      }
      Vec3 closest;
      const int t = M.Nearest(r, 2.0 * O.EdgeLength, closest);
      if (t < 0 || Norm2(closest - r) <= tolerance2)
      {
        continue;
      }
      far.push_back(i);
      int v = M.T[t][0];
      for (int k = 1; k < 3; ++k)
      {
        if (Norm2(M.X[M.T[t][k]] - r) < Norm2(M.X[v] - r))
        {
          v = M.T[t][k];
        }
      }
      const double bound = std::min(StarScore(v, M.X[v]), 1.0);
      const Vec3 old = M.X[v], oldNormal = M.Normal[v];
      const int oldHint = M.Hint[v];
      bool moved = false;
      for (double step : { 1.0, 0.5, 0.25 })
      {
        const Vec3 x = old + (r - old) * step;
        if (StarScore(v, x) >= bound && M.Move(v, x, Turn(45.0)))
        {
          if (StarScore(v, M.X[v]) >= bound)
          {
            moved = true;
            break;
          }
          M.Restore(v, old, oldNormal, oldHint); // the projection made it worse
        }
      }
      if (!moved && split && !M.Dead[t])
      {
        const auto f = M.T[t];
        const int k = Edge(f, true);
        int w = -1;
        for (int e = 0; e < (anyEdge ? 3 : 1) && w < 0; ++e)
        {
          w = M.Split(f[(k + e) % 3], f[(k + e + 1) % 3]);
          RefusedLongestSplits += e == 0 && w < 0;
        }
        if (w >= 0)
        {
          const Vec3 start = M.X[w], startNormal = M.Normal[w];
          const int startHint = M.Hint[w];
          for (double step : { 1.0, 0.5, 0.25 })
          {
            if (M.Move(w, start + (r - start) * step, Turn(45.0)) && StarScore(w, M.X[w]) >= 1.0)
            {
              break;
            }
            M.Restore(w, start, startNormal, startHint);
          }
        }
      }
    }
    return far;
  }

  /// Live triangles whose score is below 1 (those the repairs work on), ascending.
  std::vector<int> PoorTriangles()
  {
    Track();
    std::sort(Listed.begin(), Listed.end());
    Listed.erase(std::unique(Listed.begin(), Listed.end()), Listed.end());
    Listed.erase(
      std::remove_if(Listed.begin(), Listed.end(), [&](int t) { return !Flags[t]; }), Listed.end());
    std::vector<int> poor;
    std::copy_if(Listed.begin(),
      Listed.end(),
      std::back_inserter(poor),
      [&](int t) { return Flags[t] & Poor; });
    return poor;
  }
  /// Live triangles with an angle below 1 or above 179 degrees.
  int CountDegenerate()
  {
    Track();
    return Count[1];
  }
  /// Live triangles outside the angle bounds (as CountBadTriangles counts them).
  int CountOutside()
  {
    Track();
    return Count[2];
  }

  /// One round of repairs on the triangles outside the bounds; returns how many were bad.
  int Repair()
  {
    const std::vector<int> bad = PoorTriangles();
    std::vector<int> nb;
    for (int t : bad)
    {
      if (M.Dead[t] || Score(t) >= 1.0)
      {
        continue;
      }
      const auto f = M.T[t];
      const auto angle = Angles(M.X[f[0]], M.X[f[1]], M.X[f[2]]);
      const int big =
        static_cast<int>(std::max_element(angle.begin(), angle.end()) - angle.begin());
      const int small =
        static_cast<int>(std::min_element(angle.begin(), angle.end()) - angle.begin());
      // 1. Flip an edge (the one opposite the largest angle first) if that improves the pair.
      bool flipped = false;
      for (int e = 0; e < 3 && !flipped; ++e)
      {
        const int k = (big + e) % 3;
        const int a = f[(k + 1) % 3], b = f[(k + 2) % 3];
        int t1, c, t2, d;
        if (M.EdgeTriangles(a, b, t1, c, t2, d))
        {
          const double old = std::min(Score(t1), Score(t2));
          const double now = std::min(Score(M.X[a], M.X[d], M.X[c]), Score(M.X[b], M.X[c], M.X[d]));
          flipped = now > old && M.Flip(a, b, Turn(25.0));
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
        const double current = StarScore(v, M.X[v]);
        // Targets: the neighbours' centroid, and the apex that would make this triangle
        // equilateral over its opposite edge.
        const Vec3 centroid = TangentialCentroid(v, nb);
        const Vec3 &p = M.X[f[(k + 1) % 3]], &q = M.X[f[(k + 2) % 3]];
        const Vec3 mid = (p + q) * 0.5;
        const Vec3 n = M.Normal[v];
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
          const Vec3 x = M.X[v] + (attempt.first - M.X[v]) * attempt.second;
          if (StarScore(v, x) > current + 1e-6)
          {
            const Vec3 old = M.X[v], oldNormal = M.Normal[v];
            const int oldHint = M.Hint[v];
            if (M.Move(v, x, Turn(45.0)) && StarScore(v, M.X[v]) > current + 1e-6)
            {
              moved = true;
              break;
            }
            // Projection made it worse: undo exactly.
            M.Restore(v, old, oldNormal, oldHint);
          }
        }
      }
      if (moved || M.Dead[t])
      {
        continue;
      }
      // 2b. Take out a corner and fill its star's hole, when the fill is better than the star
      // (a triangle turned over, or a low-valence corner on a crease where no move is allowed).
      {
        bool removed = false;
        for (int k = 0; k < 3 && !removed; ++k)
        {
          const double before = StarScore(f[k], M.X[f[k]]);
          removed = M.RemoveVertex(f[k],
            Turn(35.0),
            false,
            [&](const std::vector<std::array<Vec3, 3>>& fill)
            {
              double worst = HUGE_VAL;
              for (const auto& c : fill)
              {
                worst = std::min(worst, Score(c[0], c[1], c[2]));
              }
              return worst > before + 1e-6;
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
      if (angle[big] * Degrees > 90.0 && M.Star[f[big]].size() == 3)
      {
        const int v = M.Split(f[(big + 1) % 3], f[(big + 2) % 3]);
        if (v >= 0)
        {
          M.Move(v, TangentialCentroid(v, nb), Turn(45.0));
          continue;
        }
      }
      // 3. A needle: collapse its shortest edge when that leaves a better neighbourhood.
      {
        const int a = f[(small + 1) % 3], b = f[(small + 2) % 3];
        const Vec3 mid = (M.X[a] + M.X[b]) * 0.5;
        const double shortest = Distance(M.X[a], M.X[b]);
        const double longest = Distance(M.X[f[(big + 1) % 3]], M.X[f[(big + 2) % 3]]);
        if (shortest < 0.8 * longest && M.Collapse(a, b, mid, Turn(35.0)))
        {
          continue;
        }
      }
      // 4. A cap: split the edge opposite the largest angle.
      if (angle[big] * Degrees > O.MaximumAngle)
      {
        const int a = f[(big + 1) % 3], b = f[(big + 2) % 3];
        const int v = M.Split(a, b);
        if (v >= 0)
        {
          // Settle the new vertex among its neighbours.
          M.Move(v, TangentialCentroid(v, nb), Turn(45.0));
        }
      }
    }
    return static_cast<int>(bad.size());
  }

  /// Moves the corners of the triangles outside the bounds, and their neighbours, by \a step
  /// along the surface in directions drawn from \a seed: repairs are deterministic and local,
  /// and where they stall this gives them another start. A move is kept when the vertex's star
  /// stays about as good as it was.
  void Shake(double step, unsigned seed)
  {
    std::vector<int> around, nb;
    for (int t : PoorTriangles())
    {
      for (int v : M.T[t])
      {
        around.push_back(v);
        M.Neighbours(v, nb);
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
      const double angle = static_cast<double>(h % 3600) / 3600.0 * 6.283185307179586;
      const Vec3& n = M.Normal[v];
      const Vec3 u = Normalized(Cross(n, std::abs(n.X) < 0.9 ? Vec3(1, 0, 0) : Vec3(0, 1, 0)));
      const Vec3 w = Cross(n, u);
      const double before = StarScore(v, M.X[v]);
      const Vec3 old = M.X[v], oldNormal = M.Normal[v];
      const int oldHint = M.Hint[v];
      if (M.Move(v, M.X[v] + (u * std::cos(angle) + w * std::sin(angle)) * step, Turn(45.0)) &&
        StarScore(v, M.X[v]) < std::min(before, 1.0) - 0.05)
      {
        M.Restore(v, old, oldNormal, oldHint);
      }
    }
  }

  /// What a triangle costs the search: nothing within the bounds, else a hundred and how far it
  /// falls short, so that an edit (which touches far fewer than a hundred triangles) is never
  /// kept for making more bad triangles. The angles alone: every edit the search makes keeps
  /// triangles from turning away from the surface, and some on a crease start so.
  static double Penalty(double score) { return score >= 1.0 ? 0.0 : 101.0 - score; }
  double Penalty(int t) const
  {
    const auto& f = M.T[t];
    return Penalty(Score(M.X[f[0]], M.X[f[1]], M.X[f[2]]));
  }
  double StarPenalty(int v) const
  {
    double sum = 0;
    for (int t : M.Star[v])
    {
      sum += Penalty(t);
    }
    return sum;
  }

  /// A randomised local search around the triangles still outside the bounds, where the
  /// repairs and shakes stalled: \a tries random edits (a move of a vertex along the surface, a
  /// flip, a split of a bad triangle's longest edge, a collapse of its shortest), each kept when
  /// the triangles it touches cost no more than before (Penalty), or, for moves and flips, a
  /// little more, by a margin drawn as in simulated annealing that shrinks to nothing over the
  /// tries. The repairs ask every edit for a strict gain of the worst triangle; here the good
  /// vertices around a bad spot drift, and the spot itself may get briefly worse, which opens
  /// ways out of the corners the repairs stall in. Ends on the mesh with the fewest bad
  /// triangles met. Deterministic: the generator is seeded.
  void Search(int tries, unsigned seed)
  {
    std::mt19937 random(seed);
    auto uniform = [&]() { return static_cast<double>(random() >> 5) / 134217728.0; };
    EditableMesh best(M);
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
          region.insert(region.end(), M.T[t].begin(), M.T[t].end());
        }
      }
      for (int ring = 0; ring < 2 && !region.empty(); ++ring)
      {
        const size_t n = region.size();
        for (size_t i = 0; i < n; ++i)
        {
          M.Neighbours(region[i], nb);
          region.insert(region.end(), nb.begin(), nb.end());
        }
        std::sort(region.begin(), region.end());
        region.erase(std::unique(region.begin(), region.end()), region.end());
      }
      if (region.empty())
      {
        break;
      }
      for (int i = 0; i < 400 && done < tries; ++i, ++done)
      {
        const int v = region[random() % region.size()];
        if (M.VertexDead[v] || M.Star[v].empty())
        {
          continue;
        }
        const double temperature = SearchTemperature * (1.0 - static_cast<double>(done) / tries);
        // A Metropolis draw: a rise of d is let through with probability exp(-d / temperature).
        const double allowance = -temperature * std::log(std::max(uniform(), 1e-300));
        const double kind = uniform();
        if (kind < 0.6)
        {
          if (SearchOffSurface && uniform() < 0.5)
          {
            SearchOffSurfaceMove(v, uniform(), uniform(), uniform(), allowance, nb);
          }
          else
          {
            SearchMove(v, uniform(), uniform(), allowance, nb);
          }
        }
        else if (kind < 0.85)
        {
          M.Neighbours(v, nb);
          SearchFlip(v, nb[random() % nb.size()], allowance);
        }
        else
        {
          SearchSplitOrCollapse(v, kind < 0.93);
        }
        const int now = CountOutside();
        if (now < fewest)
        {
          fewest = now;
          best.CopyStateFrom(M);
        }
      }
    }
    if (CountOutside() > fewest)
    {
      M.CopyStateFrom(best);
    }
  }

  /// Moves v by up to 0.4 of its mean edge along the surface, in a direction drawn from \a u,
  /// by a share drawn from \a w; undone when its star costs more than \a allowance over before.
  void SearchMove(int v, double u, double w, double allowance, std::vector<int>& nb)
  {
    const double length = MeanEdge(v, nb);
    const Vec3& n = M.Normal[v];
    const Vec3 e1 = Normalized(Cross(n, std::abs(n.X) < 0.9 ? Vec3(1, 0, 0) : Vec3(0, 1, 0)));
    const Vec3 e2 = Cross(n, e1);
    const double angle = u * 6.283185307179586;
    const Vec3 x = M.X[v] + (e1 * std::cos(angle) + e2 * std::sin(angle)) * (0.4 * w * length);
    const double before = StarPenalty(v);
    const Vec3 old = M.X[v], oldNormal = M.Normal[v];
    const int oldHint = M.Hint[v];
    if (M.Move(v, x, Turn(45.0), false, true) && StarPenalty(v) > before + allowance)
    {
      M.Restore(v, old, oldNormal, oldHint);
    }
  }

  /// Flips edge ab when the two triangles it makes cost no more than \a allowance over the two
  /// it has.
  void SearchFlip(int a, int b, double allowance)
  {
    int t1, c, t2, d;
    if (!M.EdgeTriangles(a, b, t1, c, t2, d))
    {
      return;
    }
    const double before = Penalty(t1) + Penalty(t2);
    const double after =
      Penalty(Score(M.X[a], M.X[d], M.X[c])) + Penalty(Score(M.X[b], M.X[c], M.X[d]));
    if (after <= before + allowance)
    {
      M.Flip(a, b, Turn(25.0), true);
    }
  }

  /// In the worst bad triangle at v: splits its longest edge (\a split) or collapses its
  /// shortest, when the triangles the edit makes, at the edge's midpoint, cost less than those
  /// it replaces.
  void SearchSplitOrCollapse(int v, bool split)
  {
    int worst = -1;
    double highest = 0.0;
    for (int t : M.Star[v])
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
    const auto f = M.T[worst];
    const int k = Edge(f, split);
    const int a = f[k], b = f[(k + 1) % 3];
    int t1, c, t2, d;
    if (!M.EdgeTriangles(a, b, t1, c, t2, d))
    {
      return;
    }
    const Vec3 mid = (M.X[a] + M.X[b]) * 0.5;
    if (split)
    {
      // Where the new vertex lands on the surface decides its triangles: tried, and undone by
      // the collapse back (any turn allowed: the triangles it restores were there before).
      const double before = Penalty(t1) + Penalty(t2);
      const Vec3 oldA = M.X[a], oldNormal = M.Normal[a];
      const int oldHint = M.Hint[a];
      const int w = M.Split(a, b);
      if (w >= 0 && StarPenalty(w) >= before && M.Collapse(a, w, oldA, -1.0))
      {
        M.Restore(a, oldA, oldNormal, oldHint);
      }
      return;
    }
    // The collapse: the stars of a and b but the two triangles on the edge, at the midpoint.
    double before = 0, after = 0;
    for (int end : { a, b })
    {
      for (int t : M.Star[end])
      {
        const auto& g = M.T[t];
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
            p[i] = g[i] == a || g[i] == b ? mid : M.X[g[i]];
          }
          after += Penalty(Score(p[0], p[1], p[2]));
        }
      }
    }
    if (after < before)
    {
      M.Collapse(a, b, mid, Turn(35.0));
    }
  }

  /// Off-surface repairs (after the search, where triangles outside the bounds are left): the
  /// corners of the triangles outside the bounds may leave the virtual geometry by up to
  /// OffSurfaceReach of their edges' mean length. At a knife-edge or a fin thinner than an edge
  /// (frog organ 13: folds of 140-177 degrees with edges of 0.05-2 mm in a 4 mm mesh) every
  /// position on the surface leaves some triangle of a star badly shaped, while one a little off
  /// it, inside the fin, does not. Each edit is checked as Displace's are (turn, clash), the turn
  /// up to OffSurfaceTurn, and by KeepsApart.
  static constexpr double OffSurfaceTurn = 85.0;

  /// The distance from \a p to the nearest of the triangles \a ids at \a corners that \a u is no
  /// corner of (HUGE_VAL: none).
  static double NearestOther(const Vec3& p,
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
        nearest2 = std::min(nearest2,
          ClosestPointOnTriangle(p, corners[i][0], corners[i][1], corners[i][2], a, b, c));
      }
    }
    return std::sqrt(nearest2);
  }

  /// Off-surface edits may not bring the mesh near itself: where they folded a fin flat, tetgen
  /// gave up on frog organ 13's model ("two facets nearly overlap"). Vertex v (with w merged
  /// into it, for a collapse) at x must stay a twentieth of an edge from every triangle it is no
  /// corner of, and the corners of its new triangles \a newIds (at \a newCorners, replacing
  /// \a oldIds at \a oldCorners) as far from those of them they are no corner of, unless they
  /// were nearer before (the rule MatchVolume's offsets keep). A twentieth of the triangles' own
  /// mean edge let more edits through (frog organ 13: 47 bad triangles left instead of 116), but
  /// tetgen then failed an assertion on the model.
  bool KeepsApart(int v,
    int w,
    const Vec3& x,
    const std::vector<std::array<int, 3>>& oldIds,
    const std::vector<std::array<Vec3, 3>>& oldCorners,
    const std::vector<std::array<int, 3>>& newIds,
    const std::vector<std::array<Vec3, 3>>& newCorners) const
  {
    const double gap = 0.05 * O.EdgeLength;
    const double after = M.Clearance(v, x, gap, w);
    if (after < gap)
    {
      double before = M.Clearance(v, M.X[v], gap, w);
      if (w >= 0)
      {
        before = std::min(before, M.Clearance(w, M.X[w], gap, v));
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
        const double now = NearestOther(M.X[u], u, newIds, newCorners);
        if (now < gap && now < NearestOther(M.X[u], u, oldIds, oldCorners))
        {
          return false;
        }
      }
    }
    return true;
  }

  /// KeepsApart for v moved to x.
  bool MoveKeepsApart(int v, const Vec3& x) const
  {
    std::vector<std::array<int, 3>> ids;
    std::vector<std::array<Vec3, 3>> before, after;
    for (int t : M.Star[v])
    {
      const auto& f = M.T[t];
      ids.push_back(f);
      before.push_back({ M.X[f[0]], M.X[f[1]], M.X[f[2]] });
      after.push_back(before.back());
      for (int k = 0; k < 3; ++k)
      {
        after.back()[k] = f[k] == v ? x : after.back()[k];
      }
    }
    return KeepsApart(v, -1, x, ids, before, ids, after);
  }

  /// KeepsApart for edge ab collapsed into a at x (t1, t2: the triangles on the edge).
  bool CollapseKeepsApart(int a, int b, int t1, int t2, const Vec3& x) const
  {
    std::vector<std::array<int, 3>> oldIds, newIds;
    std::vector<std::array<Vec3, 3>> before, after;
    for (int end : { a, b })
    {
      for (int t : M.Star[end])
      {
        const auto& f = M.T[t];
        if (end == b && (t == t1 || t == t2))
        {
          continue; // listed with a's star
        }
        oldIds.push_back(f);
        before.push_back({ M.X[f[0]], M.X[f[1]], M.X[f[2]] });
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

  /// Mean length of v's edges; \a nb gets its neighbours.
  double MeanEdge(int v, std::vector<int>& nb) const
  {
    M.Neighbours(v, nb);
    double length = 0;
    for (int u : nb)
    {
      length += Distance(M.X[u], M.X[v]);
    }
    return length / static_cast<double>(std::max<size_t>(nb.size(), 1));
  }

  /// Moves v off the surface to the best of a few dozen nearby points (its neighbours' centroid
  /// in space, and random offsets of 3-30% of its edges drawn from \a salt) where its star's
  /// worst triangle is better; the best first, down the list until one passes the checks and
  /// stays within the reach.
  bool MoveOffSurface(int v, uint64_t salt, std::vector<int>& nb)
  {
    const double length = MeanEdge(v, nb);
    Vec3 centroid;
    for (int u : nb)
    {
      centroid += M.X[u];
    }
    centroid = centroid / static_cast<double>(std::max<size_t>(nb.size(), 1));
    const double current = StarScore(v, M.X[v]);
    std::vector<std::pair<double, Vec3>> better;
    Vec3 best = M.X[v];
    double bestScore = current;
    auto consider = [&](const Vec3& x)
    {
      const double s = StarScore(v, x);
      if (s > current + 1e-6)
      {
        better.push_back({ s, x });
      }
      if (s > bestScore)
      {
        bestScore = s;
        best = x;
      }
    };
    for (double step : { 1.0, 0.5, 0.25 })
    {
      consider(M.X[v] + (centroid - M.X[v]) * step);
    }
    // Half the offsets around the vertex, half around the best point found so far.
    uint64_t h = (static_cast<uint64_t>(v) + 1) * 0x9E3779B97F4A7C15ull ^ salt;
    for (int s = 0; s < 64; ++s)
    {
      h ^= h >> 29;
      h *= 0x94D049BB133111EBull;
      h ^= h >> 32;
      const double z = static_cast<double>(h & 0xFFFF) / 65535.0 * 2 - 1;
      const double angle = static_cast<double>((h >> 16) & 0xFFFF) / 65535.0 * 6.283185307179586;
      const double r = std::sqrt(std::max(0.0, 1 - z * z));
      const Vec3 direction(r * std::cos(angle), r * std::sin(angle), z);
      constexpr double scales[] = { 0.03, 0.08, 0.15, 0.3 };
      consider((s < 32 ? M.X[v] : best) + direction * (scales[s % 4] * length));
    }
    std::sort(better.begin(),
      better.end(),
      [](const std::pair<double, Vec3>& p, const std::pair<double, Vec3>& q)
      { return p.first > q.first; });
    const double cosTurn = std::cos(OffSurfaceTurn / Degrees);
    for (size_t i = 0; i < better.size() && i < 12; ++i)
    {
      const Vec3& x = better[i].second;
      if (M.OffSurface(v, x) <= O.OffSurfaceReach * length && MoveKeepsApart(v, x) &&
        M.Displace(v, x, cosTurn))
      {
        return true;
      }
    }
    return false;
  }

  /// Collapses t's shortest edge, off the surface: to its midpoint or either end, whichever
  /// leaves the merged star's worst triangle best, when that is better than the two stars' worst.
  bool CollapseOffSurface(int t)
  {
    const auto f = M.T[t];
    const int k = Edge(f, false);
    const int a = f[k], b = f[(k + 1) % 3];
    int t1, c, t2, d;
    if (!M.EdgeTriangles(a, b, t1, c, t2, d))
    {
      return false;
    }
    const double before = std::min(StarScore(a, M.X[a]), StarScore(b, M.X[b]));
    Vec3 best;
    double bestScore = before;
    for (const Vec3& x : { (M.X[a] + M.X[b]) * 0.5, M.X[a], M.X[b] })
    {
      double worst = HUGE_VAL;
      for (int end : { a, b })
      {
        for (int s : M.Star[end])
        {
          if (s == t1 || s == t2)
          {
            continue;
          }
          Vec3 p[3];
          for (int i = 0; i < 3; ++i)
          {
            p[i] = M.T[s][i] == a || M.T[s][i] == b ? x : M.X[M.T[s][i]];
          }
          worst = std::min(worst, Score(p[0], p[1], p[2]));
        }
      }
      if (worst > bestScore + 1e-6)
      {
        bestScore = worst;
        best = x;
      }
    }
    return bestScore > before + 1e-6 && CollapseKeepsApart(a, b, t1, t2, best) &&
      M.Collapse(a, b, best, std::cos(OffSurfaceTurn / Degrees), false);
  }

  /// Rounds of off-surface repairs on the triangles outside the bounds: a flip that betters the
  /// pair, else each corner moved (MoveOffSurface), then the shortest edge collapsed
  /// (CollapseOffSurface). Ends when a round changes nothing; returns the edits made.
  int RepairOffSurface(int rounds, unsigned seed)
  {
    std::vector<int> nb;
    int edits = 0;
    for (int round = 0; round < rounds; ++round)
    {
      const uint64_t salt =
        (static_cast<uint64_t>(round) + 1000 * static_cast<uint64_t>(seed) + 7) *
        0xBF58476D1CE4E5B9ull;
      int done = 0;
      for (int t : PoorTriangles())
      {
        if (M.Dead[t] || Score(t) >= 1.0)
        {
          continue;
        }
        const auto f = M.T[t];
        bool flipped = false;
        for (int k = 0; k < 3 && !flipped; ++k)
        {
          const int a = f[k], b = f[(k + 1) % 3];
          int t1, c, t2, d;
          if (M.EdgeTriangles(a, b, t1, c, t2, d))
          {
            const double old = std::min(Score(t1), Score(t2));
            const double now =
              std::min(Score(M.X[a], M.X[d], M.X[c]), Score(M.X[b], M.X[c], M.X[d]));
            flipped = now > old + 1e-6 && M.Flip(a, b, Turn(75.0), true);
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
        if (!M.Dead[t] && Score(t) < 1.0)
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

  /// Search's moves go off the surface too (half of them), within the reach (see
  /// SearchOffSurfaceMove).
  bool SearchOffSurface = false;

  /// Moves v off the surface by up to 0.4 of its mean edge in a direction drawn from \a u, \a z
  /// and a share drawn from \a w, within the reach; undone as SearchMove's are.
  void SearchOffSurfaceMove(int v,
    double u,
    double z,
    double w,
    double allowance,
    std::vector<int>& nb)
  {
    const double length = MeanEdge(v, nb);
    const double angle = u * 6.283185307179586;
    const double zz = 2 * z - 1, r = std::sqrt(std::max(0.0, 1 - zz * zz));
    const Vec3 x = M.X[v] + Vec3(r * std::cos(angle), r * std::sin(angle), zz) * (0.4 * w * length);
    if (M.OffSurface(v, x) > O.OffSurfaceReach * length || !MoveKeepsApart(v, x))
    {
      return;
    }
    const double before = StarPenalty(v);
    const Vec3 old = M.X[v];
    if (M.Displace(v, x, std::cos(OffSurfaceTurn / Degrees)) && StarPenalty(v) > before + allowance)
    {
      M.Restore(v, old, M.Normal[v], M.Hint[v]);
    }
  }

  /// The largest turn from the surface a repair may give a triangle, as the edits want it.
  /// Relax widens it for the triangles left on sharp creases, whose neighbours turn that much
  /// already.
  double Turn(double degrees) const { return std::cos(std::min(degrees + Relax, 75.0) / Degrees); }

private:
  /// What the repairs and the measures of a round ask of a triangle, as bits.
  enum : unsigned char
  {
    Poor = 1,       ///< score below 1
    Degenerate = 2, ///< an angle below 1 or above 179 degrees
    Outside = 4     ///< outside the angle bounds
  };
  unsigned char Classify(int t) const
  {
    if (M.Dead[t])
    {
      return 0;
    }
    const auto& f = M.T[t];
    const Vec3 &a = M.X[f[0]], &b = M.X[f[1]], &c = M.X[f[2]];
    return (Score(t) < 1.0 ? Poor : 0) |
      (OutsideAngles(a, b, c, CosDegenerate[0], CosDegenerate[1]) ? Degenerate : 0) |
      (OutsideAngles(a, b, c, CosBounds[0], CosBounds[1]) ? Outside : 0);
  }

  /// Brings Flags, Count and Listed up to date with the mesh's log of edited triangles. A round
  /// of repairs edits a few dozen triangles of tens of thousands: scanning them all for each
  /// round's work list and measures was nearly all the repairs' time on the benchmark's fine
  /// liver. A whole scan is left for where the mesh was copied back (EditedAll).
  void Track()
  {
    if (M.EditedAll)
    {
      Flags.assign(M.T.size(), 0);
      vtkSMPTools::For(0,
        static_cast<vtkIdType>(M.T.size()),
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
      M.EditedAll = false;
      M.Edited.clear();
      return;
    }
    if (Flags.size() > M.T.size())
    {
      // Cut back to a copy with fewer triangles: those past its end go, and their bits.
      for (size_t t = M.T.size(); t < Flags.size(); ++t)
      {
        for (int k = 0; k < 3; ++k)
        {
          Count[k] -= (Flags[t] >> k) & 1;
        }
      }
      const int end = static_cast<int>(M.T.size());
      Listed.erase(std::remove_if(Listed.begin(), Listed.end(), [end](int t) { return t >= end; }),
        Listed.end());
    }
    Flags.resize(M.T.size(), 0);
    for (int t : M.Edited)
    {
      if (static_cast<size_t>(t) >= M.T.size())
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
    M.Edited.clear();
  }

public:
  EditableMesh& M;
  const ImprovementOptions& O;
  const double CosDegenerate[2] = { std::cos(1.0 / Degrees), std::cos(179.0 / Degrees) };
  const double CosBounds[2] = { std::cos(O.MinimumAngle / Degrees),
    std::cos(O.MaximumAngle / Degrees) };
  std::vector<unsigned char> Flags; ///< Classify's bits for each triangle, as Track last saw it
  std::array<int, 3> Count{};       ///< live triangles with each bit
  std::vector<int> Listed;          ///< every triangle with a bit, and some without, any order
  bool Untangled = false;
  bool Refilled = false; ///< regions were filled anew, with long edges
  /// Where the refinement may edit (IsActive); empty: everywhere.
  std::vector<unsigned char> Active;
  /// For each input vertex, the triangle the last pull pass found within the tolerance of it
  /// (or -1): tested first the next time, it spares most vertices the search (the searches were
  /// a quarter of the fine liver's remeshing instructions).
  std::vector<int> Witness;
  /// Splits of a triangle's longest edge that PullOnce was refused (the only place where
  /// \a anyEdge changes what it does).
  size_t RefusedLongestSplits = 0;
  double Relax = 0; ///< degrees
  /// Search's starting temperature, in the units of Penalty's shortfall (a score of 1 minus
  /// the triangle's).
  double SearchTemperature = 0.05;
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
  Improver improver(mesh, options);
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
  Improver improver(mesh, options);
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

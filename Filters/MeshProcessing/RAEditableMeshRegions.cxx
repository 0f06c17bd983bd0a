// EditableMesh's region edits: growing and unpinching regions, tracing their outlines, and
// filling them anew (RetriangulateRegion, FillHole, RemoveVertex).
#include "RAEditableMesh.h"

#include <algorithm>
#include <iterator>
#include <map>
#include <unordered_map>
#include <unordered_set>

namespace ra
{
std::vector<int> EditableMesh::Grown(const std::vector<int>& region) const
{
  // The corners made distinct first: a corner is shared by about six triangles of a region, and
  // its star would come as often.
  std::vector<int> corners;
  corners.reserve(3 * region.size());
  for (int t : region)
  {
    corners.insert(corners.end(), T[t].begin(), T[t].end());
  }
  std::sort(corners.begin(), corners.end());
  corners.erase(std::unique(corners.begin(), corners.end()), corners.end());
  std::vector<int> out = region;
  for (int v : corners)
  {
    out.insert(out.end(), Star[v].begin(), Star[v].end());
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

std::vector<int> EditableMesh::Unpinched(const std::vector<int>& region, size_t maxTriangles) const
{
  std::vector<int> out = region;
  std::unordered_set<int> inside(out.begin(), out.end());
  // Each pass takes in the stars of the pinches it finds, which can make new ones one ring out;
  // a region that outgrows the cap is left for the caller to refuse.
  for (int pass = 0; pass < 8 && out.size() <= maxTriangles; ++pass)
  {
    std::unordered_map<int, int> leaving; // outline vertex -> outline edges leaving it
    std::vector<int> pinches;
    for (int t : out)
    {
      const auto& f = T[t];
      for (int k = 0; k < 3; ++k)
      {
        int t1, c, t2, d;
        if (EdgeTriangles(f[k], f[(k + 1) % 3], t1, c, t2, d) && !inside.count(t2) &&
          ++leaving[f[k]] == 2)
        {
          pinches.push_back(f[k]);
        }
      }
    }
    if (pinches.empty())
    {
      break;
    }
    for (int v : pinches)
    {
      for (int t : Star[v])
      {
        if (inside.insert(t).second)
        {
          out.push_back(t);
        }
      }
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

bool EditableMesh::ChainOutline(const std::vector<std::pair<int, int>>& edges,
  std::vector<int>& loop)
{
  loop.clear();
  if (edges.empty())
  {
    return false;
  }
  loop.push_back(edges[0].first);
  for (size_t step = 0; step < edges.size(); ++step)
  {
    const int from = loop.back();
    const auto next = std::find_if(
      edges.begin(), edges.end(), [&](const std::pair<int, int>& e) { return e.first == from; });
    if (next == edges.end())
    {
      return false;
    }
    loop.push_back(next->second);
  }
  if (loop.back() != loop.front())
  {
    return false;
  }
  loop.pop_back();
  std::vector<int> sorted = loop;
  std::sort(sorted.begin(), sorted.end());
  return std::adjacent_find(sorted.begin(), sorted.end()) == sorted.end();
}

bool EditableMesh::HasKeptEdge(int a, int b, const std::vector<int>& removed) const
{
  for (int t : Star[a])
  {
    const auto& f = T[t];
    if ((f[0] == b || f[1] == b || f[2] == b) &&
      std::find(removed.begin(), removed.end(), t) == removed.end())
    {
      return true;
    }
  }
  return false;
}

bool EditableMesh::ChainOutlines(const std::vector<std::pair<int, int>>& edges,
  std::vector<std::vector<int>>& loops)
{
  loops.clear();
  std::unordered_map<int, int> from; // a vertex -> its one edge out
  for (size_t e = 0; e < edges.size(); ++e)
  {
    if (!from.emplace(edges[e].first, static_cast<int>(e)).second)
    {
      return false;
    }
  }
  std::vector<char> used(edges.size(), 0);
  for (size_t start = 0; start < edges.size(); ++start)
  {
    if (used[start])
    {
      continue;
    }
    std::vector<int> loop;
    int head = -1;
    for (int e = static_cast<int>(start); !used[e];)
    {
      used[e] = 1;
      loop.push_back(edges[e].first);
      head = edges[e].second;
      const auto next = from.find(head);
      if (next == from.end())
      {
        return false;
      }
      e = next->second;
    }
    if (head != loop.front())
    {
      return false;
    }
    loops.push_back(std::move(loop));
  }
  return true;
}

bool EditableMesh::StitchLoops(const std::vector<int>& a,
  const std::vector<int>& b,
  double cosMaxTurn,
  const std::vector<int>& removed,
  std::vector<std::array<int, 3>>& ids,
  std::vector<std::array<Vec3, 3>>& corners) const
{
  ids.clear();
  corners.clear();
  const int n = static_cast<int>(a.size()), m = static_cast<int>(b.size());
  if (n < 3 || m < 3)
  {
    return false;
  }
  int start = 0;
  for (int j = 1; j < m; ++j)
  {
    if (Norm2(X[b[j]] - X[a[0]]) < Norm2(X[b[start]] - X[a[0]]))
    {
      start = j;
    }
  }
  auto A = [&](int i) { return a[i % n]; };
  auto B = [&](int j) { return b[((start - j) % m + m) % m]; };
  auto kept = [&](int t) { return std::find(removed.begin(), removed.end(), t) == removed.end(); };
  auto connected = [&](int x, int y) { return HasKeptEdge(x, y, removed); };
  // Round a tube thinner than the geometry's normals are averaged over, those normals say little:
  // a band's triangles must face the way the triangles that stay do at their corners.
  auto around = [&](int x)
  {
    Vec3 n;
    for (int t : Star[x])
    {
      if (kept(t))
      {
        n += AreaVector(X[T[t][0]], X[T[t][1]], X[T[t][2]]);
      }
    }
    return Norm(n) > 0 ? Normalized(n) : n;
  };
  auto faces = [&](int x, int y, int z)
  {
    const Vec3 n = AreaVector(X[x], X[y], X[z]);
    const double nn = Norm(n);
    const Vec3 side = around(x) + around(y) + around(z);
    return !IsDegenerate(n, X[x], X[y], X[z]) && Norm(side) > 0 &&
      Dot(n, Normalized(side)) >= cosMaxTurn * nn;
  };
  // The squared length of new edge uv of triangle xyz, or infinity where it may not be made.
  auto cost = [&](int x, int y, int z, int u, int v)
  { return connected(u, v) || !faces(x, y, z) ? HUGE_VAL : Norm2(X[u] - X[v]); };
  int i = 0, j = 0;
  while (i < n || j < m)
  {
    const double alongA = i < n ? cost(A(i), A(i + 1), B(j), A(i + 1), B(j)) : HUGE_VAL;
    const double alongB = j < m ? cost(B(j + 1), B(j), A(i), A(i), B(j + 1)) : HUGE_VAL;
    if (alongA == HUGE_VAL && alongB == HUGE_VAL)
    {
      return false;
    }
    const bool advanceA = alongA <= alongB;
    const std::array<int, 3> f = advanceA ? std::array<int, 3>{ A(i), A(i + 1), B(j) }
                                          : std::array<int, 3>{ B(j + 1), B(j), A(i) };
    (advanceA ? i : j) += 1;
    ids.push_back(f);
    corners.push_back({ X[f[0]], X[f[1]], X[f[2]] });
  }
  return true;
}

void EditableMesh::ReplaceTriangles(const std::vector<int>& old,
  const std::vector<std::array<int, 3>>& ids)
{
  for (int t : old)
  {
    for (int x : T[t])
    {
      auto& star = Star[x];
      star.erase(std::remove(star.begin(), star.end(), t), star.end());
    }
  }
  for (size_t i = 0; i < old.size(); ++i)
  {
    const int t = old[i];
    if (i < ids.size())
    {
      T[t] = ids[i];
      for (int x : T[t])
      {
        Star[x].push_back(t);
      }
      Reindex(t);
    }
    else
    {
      Unindex(t);
      Dead[t] = 1;
    }
  }
}

bool EditableMesh::FillHole(const std::vector<int>& loop,
  const Vec3& origin,
  const Vec3& normal,
  double cosMaxTurn,
  const std::vector<int>& removed,
  std::vector<std::array<int, 3>>& ids,
  std::vector<std::array<Vec3, 3>>& corners) const
{
  ids.clear();
  corners.clear();
  const Vec3 u =
    Normalized(Cross(normal, std::abs(normal[0]) < 0.9 ? Vec3{ 1, 0, 0 } : Vec3{ 0, 1, 0 }));
  const Vec3 w = Cross(normal, u);
  auto flat = [&](int i) {
    return std::array<double, 2>{ Dot(X[i] - origin, u), Dot(X[i] - origin, w) };
  };
  auto turn = [&](int a, int b, int c)
  {
    const auto p = flat(a), q = flat(b), r = flat(c);
    return (q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0]);
  };
  auto kept = [&](int t) { return std::find(removed.begin(), removed.end(), t) == removed.end(); };
  auto connected = [&](int a, int b) { return HasKeptEdge(a, b, removed); };
  std::vector<int> polygon = loop;
  while (polygon.size() > 3)
  {
    const int m = static_cast<int>(polygon.size());
    int best = -1;
    double bestAngle = -1;
    for (int i = 0; i < m; ++i)
    {
      const int a = polygon[(i + m - 1) % m], b = polygon[i], c = polygon[(i + 1) % m];
      if (turn(a, b, c) <= 0 || connected(a, c) || !Faces(X[a], X[b], X[c], a, b, c, cosMaxTurn))
      {
        continue;
      }
      bool empty = true;
      for (int j = 0; j < m && empty; ++j)
      {
        const int x = polygon[j];
        if (x != a && x != b && x != c)
        {
          empty = !(turn(a, b, x) > 0 && turn(b, c, x) > 0 && turn(c, a, x) > 0);
        }
      }
      const auto angles = Angles(X[a], X[b], X[c]);
      const double smallest = std::min({ angles[0], angles[1], angles[2] });
      if (empty && smallest > bestAngle)
      {
        best = i;
        bestAngle = smallest;
      }
    }
    if (best < 0)
    {
      return false;
    }
    const int a = polygon[(best + m - 1) % m], b = polygon[best], c = polygon[(best + 1) % m];
    ids.push_back({ a, b, c });
    corners.push_back({ X[a], X[b], X[c] });
    polygon.erase(polygon.begin() + best);
  }
  const int a = polygon[0], b = polygon[1], c = polygon[2];
  if (turn(a, b, c) <= 0 || !Faces(X[a], X[b], X[c], a, b, c, cosMaxTurn))
  {
    return false;
  }
  for (int t : Star[a])
  {
    const auto& f = T[t];
    const bool hasB = f[0] == b || f[1] == b || f[2] == b;
    const bool hasC = f[0] == c || f[1] == c || f[2] == c;
    if (hasB && hasC && kept(t))
    {
      return false; // abc is a face already (the hole sat on a tetrahedron's side)
    }
  }
  ids.push_back({ a, b, c });
  corners.push_back({ X[a], X[b], X[c] });
  return true;
}

bool EditableMesh::RetriangulateRegion(const std::vector<int>& region,
  double cosMaxTurn,
  bool untangle,
  size_t maxTriangles,
  bool annulus)
{
  if (region.size() < 2 || region.size() > maxTriangles)
  {
    return false;
  }
  auto inRegion = [&](int t) { return std::find(region.begin(), region.end(), t) != region.end(); };
  // The outline: edges whose other triangle is outside, head to tail in the triangles'
  // orientation.
  std::vector<std::pair<int, int>> edges;
  std::vector<int> vertices;
  for (int t : region)
  {
    if (Dead[t])
    {
      return false;
    }
    const auto& f = T[t];
    for (int k = 0; k < 3; ++k)
    {
      const int a = f[k], b = f[(k + 1) % 3];
      vertices.push_back(a);
      int t1, c, t2, d;
      if (!EdgeTriangles(a, b, t1, c, t2, d))
      {
        return false;
      }
      if (!inRegion(t2))
      {
        edges.push_back({ a, b });
      }
    }
  }
  if (edges.size() < 3)
  {
    return false;
  }
  std::sort(vertices.begin(), vertices.end());
  vertices.erase(std::unique(vertices.begin(), vertices.end()), vertices.end());
  std::vector<int> loop;
  std::vector<std::vector<int>> loops;
  if (ChainOutline(edges, loop))
  {
    loops = { loop };
  }
  else if (!annulus || !ChainOutlines(edges, loops) || loops.size() != 2)
  {
    return false; // more than one loop, or one that passes a vertex twice
  }
  else
  {
    loop = loops[0];
    loop.insert(loop.end(), loops[1].begin(), loops[1].end());
  }
  std::vector<int> sorted = loop;
  std::sort(sorted.begin(), sorted.end());
  if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end())
  {
    return false; // the two outlines share a vertex
  }
  // A disk: its inner vertices lie in the region only, and V - E + F = 1.
  std::vector<int> inner;
  std::set_difference(
    vertices.begin(), vertices.end(), sorted.begin(), sorted.end(), std::back_inserter(inner));
  for (int v : inner)
  {
    for (int t : Star[v])
    {
      if (!inRegion(t))
      {
        return false;
      }
    }
  }
  // A disk, V - E + F = 1; a band, 0.
  const size_t innerEdges = (3 * region.size() - edges.size()) / 2;
  if (static_cast<long>(vertices.size()) - static_cast<long>(innerEdges + edges.size()) +
      static_cast<long>(region.size()) !=
    2 - static_cast<long>(loops.size()))
  {
    return false;
  }
  Vec3 centre, normal;
  for (int v : vertices)
  {
    centre += X[v];
    normal += Normal[v];
  }
  centre = centre / static_cast<double>(vertices.size());
  if (!(Norm(normal) > 0))
  {
    return false;
  }
  normal = Normalized(normal);
  std::vector<std::array<int, 3>> ids;
  std::vector<std::array<Vec3, 3>> corners;
  if (loops.size() == 2 ? !StitchLoops(loops[0], loops[1], cosMaxTurn, region, ids, corners)
                        : !FillHole(loop, centre, normal, cosMaxTurn, region, ids, corners))
  {
    return false;
  }
  for (int x : loop)
  {
    int uses = 0, before = 0;
    for (const auto& f : ids)
    {
      uses += f[0] == x || f[1] == x || f[2] == x;
    }
    for (int t : Star[x])
    {
      before += !inRegion(t);
    }
    if (before + uses < 3)
    {
      return false;
    }
  }
  if (untangle ? !ClashesLess(ids, corners, region) : !StaysClear(ids, corners, region))
  {
    return false;
  }
  // The fill has loop - 2 triangles, the region as many plus two per inner vertex.
  ReplaceTriangles(region, ids);
  for (int v : inner)
  {
    Star[v].clear();
    VertexDead[v] = 1;
  }
  return true;
}

bool EditableMesh::RemoveVertex(int v, double cosMaxTurn, bool untangle, const Accept& accept)
{
  // The link of v as one loop, in the orientation of its triangles (each gives edge a -> b).
  const std::vector<int>& star = Star[v];
  const int n = static_cast<int>(star.size());
  if (n < 3 || n > 16)
  {
    return false;
  }
  std::vector<std::pair<int, int>> edges;
  for (int t : star)
  {
    const auto& f = T[t];
    const int k = f[0] == v ? 0 : (f[1] == v ? 1 : 2);
    edges.push_back({ f[(k + 1) % 3], f[(k + 2) % 3] });
  }
  std::vector<int> loop;
  if (!ChainOutline(edges, loop))
  {
    return false; // v is pinched: its link passes a vertex twice
  }
  std::vector<std::array<int, 3>> ids;
  std::vector<std::array<Vec3, 3>> corners;
  if (!FillHole(loop, X[v], Normal[v], cosMaxTurn, star, ids, corners))
  {
    return false;
  }
  // Every loop vertex keeps three neighbours at least.
  for (int x : loop)
  {
    int uses = 0;
    for (const auto& f : ids)
    {
      uses += f[0] == x || f[1] == x || f[2] == x;
    }
    if (static_cast<int>(Star[x].size()) - 2 + uses < 3)
    {
      return false;
    }
  }
  if (accept && !accept(corners))
  {
    return false;
  }
  // Untangling takes no more intersections than before: a removal takes a vertex away, so a
  // chain of them ends, and the first of two neighbouring removals may not separate anything yet.
  if (untangle ? !ClashesLess(ids, corners, star, true) : !StaysClear(ids, corners, star))
  {
    return false;
  }
  // n - 2 new triangles take the slots of the first n - 2 of the star; the last two die.
  ReplaceTriangles(std::vector<int>(star), ids);
  Star[v].clear();
  VertexDead[v] = 1;
  return true;
}
}

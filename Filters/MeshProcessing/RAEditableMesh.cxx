#include "RAEditableMesh.h"

#include "vtkSMPTools.h"

#include <algorithm>
#include <atomic>
#include <iterator>
#include <unordered_map>
#include <unordered_set>

namespace ra
{
namespace
{
uint64_t NewMeshId()
{
  static std::atomic<uint64_t> next{ 1 };
  return next++;
}

/// ForEachVertexInBlocks' state on the thread visiting a vertex: what the vertex's edits may
/// reach, its block's log of edited triangles and scratch, and whether an edit was put off.
/// (Thread-local storage in a shared library costs a call per access: only the block sweep uses
/// it, the edits on one core never.)
struct BlockVisit
{
  Box Reach;
  std::vector<int>* Log = nullptr;
  EditScratch* Scratch = nullptr;
  bool Deferred = false;
};
thread_local BlockVisit Visiting;
}

bool EditableMesh::Deferred()
{
  return Visiting.Deferred;
}

void EditableMesh::ForEachVertexInBlocks(const std::function<void(int)>& visit)
{
  const int nv = static_cast<int>(X.size());
  auto live = [&](int v) { return !VertexDead[v] && !Star[v].empty(); };
  // A vertex's edits reach its star: triangles that hold it, none wider than the widest live one
  // now (reach) unless a neighbour's edit widened it. Each edit is held to the box of half-side
  // reach around its vertex (WithinBlock), so no triangle edited in the sweep is wider than
  // 2 reach, and a check meets the triangles listed in the grid cells that box overlaps. Two
  // vertices of one colour lie more than a block apart on some axis: with blocks of 4 reach and
  // two cells, their boxes, the cells around them and the triangles listed there never meet.
  double reach = 0;
  for (size_t t = 0; t < T.size(); ++t)
  {
    if (!Dead[t])
    {
      reach = std::max(reach, Slots[t].Bounds.Side());
    }
  }
  const double side = 1.01 * (4 * reach + 2 * Grid.CellSize());
  struct Entry
  {
    int Colour;
    uint64_t Block;
    int V;
    bool operator<(const Entry& o) const
    {
      return Colour != o.Colour ? Colour < o.Colour
                                : (Block != o.Block ? Block < o.Block : V < o.V);
    }
  };
  std::vector<Entry> entries;
  entries.reserve(nv);
  for (int v = 0; v < nv; ++v)
  {
    if (live(v))
    {
      const int64_t i = static_cast<int64_t>(std::floor(X[v].X / side));
      const int64_t j = static_cast<int64_t>(std::floor(X[v].Y / side));
      const int64_t k = static_cast<int64_t>(std::floor(X[v].Z / side));
      entries.push_back(
        { static_cast<int>((i & 1) | (j & 1) << 1 | (k & 1) << 2), CellKey(i, j, k), v });
    }
  }
  std::sort(entries.begin(), entries.end());
  // Blocks as runs of entries, and where each colour's blocks begin.
  std::vector<std::pair<size_t, size_t>> blocks;
  std::array<size_t, 9> colourBegin{};
  for (size_t e = 0; e < entries.size(); ++e)
  {
    if (e == 0 || entries[e].Block != entries[e - 1].Block ||
      entries[e].Colour != entries[e - 1].Colour)
    {
      blocks.push_back({ e, e });
    }
    blocks.back().second = e + 1;
  }
  for (int c = 0, b = 0; c <= 8; ++c)
  {
    while (b < static_cast<int>(blocks.size()) && entries[blocks[b].first].Colour < c)
    {
      ++b;
    }
    colourBegin[c] = b;
  }
  // A small mesh (or one flattened to a point) has too few blocks to share out.
  if (!(reach > 0) || blocks.size() < 16)
  {
    for (int v = 0; v < nv; ++v)
    {
      if (live(v))
      {
        visit(v);
      }
    }
    return;
  }
  const Vec3 half{ reach, reach, reach };
  std::vector<int> deferred;
  for (int c = 0; c < 8; ++c)
  {
    const size_t first = colourBegin[c], count = colourBegin[c + 1] - first;
    std::vector<std::vector<int>> logs(count), later(count);
    InBlocks = true;
    auto run = [&](vtkIdType begin, vtkIdType end)
    {
      EditScratch scratch;
      Visiting.Scratch = &scratch;
      for (vtkIdType b = begin; b < end; ++b)
      {
        Visiting.Log = &logs[b];
        const auto& range = blocks[first + b];
        for (size_t e = range.first; e < range.second; ++e)
        {
          const int v = entries[e].V;
          Visiting.Reach = Box();
          Visiting.Reach.Add(X[v] - half);
          Visiting.Reach.Add(X[v] + half);
          Visiting.Deferred = false;
          visit(v);
          if (Visiting.Deferred)
          {
            later[b].push_back(v);
          }
        }
      }
      Visiting.Log = nullptr;
      Visiting.Scratch = nullptr;
    };
    vtkSMPTools::For(0, static_cast<vtkIdType>(count), 1, run);
    InBlocks = false;
    for (const auto& log : logs)
    {
      for (int t : log)
      {
        LogEdit(t);
      }
    }
    for (const auto& l : later)
    {
      deferred.insert(deferred.end(), l.begin(), l.end());
    }
  }
  std::sort(deferred.begin(), deferred.end());
  for (int v : deferred)
  {
    Visiting.Deferred = false;
    visit(v);
  }
  Visiting.Deferred = false;
}

bool EditableMesh::WithinBlock(const std::vector<std::array<Vec3, 3>>& corners,
  const std::vector<int>& star) const
{
  for (size_t i = 0; i < corners.size(); ++i)
  {
    const Box now = TriangleBox(corners[i]);
    const Box& was = Slots[star[i]].Bounds;
    if (!Visiting.Reach.Contains(now) || !Visiting.Reach.Contains(was) ||
      (!Grid.SameCells(was, now) && !Grid.HasCells(now)))
    {
      return false;
    }
  }
  return true;
}

EditableMesh::EditableMesh(const VirtualGeometry& geometry,
  std::vector<Vec3> points,
  std::vector<std::array<int, 3>> triangles,
  const std::vector<int>* locations)
  : X(std::move(points))
  , T(std::move(triangles))
  , Id(NewMeshId())
  , Geometry(geometry)
{
  const size_t nv = X.size();
  Normal.resize(nv);
  Hint.assign(nv, -1);
  VertexDead.assign(nv, 0);
  Dead.assign(T.size(), 0);
  Star.assign(nv, {});
  for (size_t t = 0; t < T.size(); ++t)
  {
    for (int v : T[t])
    {
      Star[v].push_back(static_cast<int>(t));
    }
  }
  // The points are on the geometry already (re-projecting would move them: lifting from the
  // closest flat triangle is not idempotent); only find where they are.
  vtkSMPTools::For(0,
    static_cast<vtkIdType>(nv),
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType v = begin; v < end; ++v)
      {
        const VirtualGeometry::Location at =
          Geometry.Locate(X[v], locations ? (*locations)[v] : -1);
        Hint[v] = at.Triangle;
        Normal[v] = Geometry.FrameNormal(at);
      }
    });
  Mark.assign(nv, 0);
  double edges = 0;
  for (const auto& t : T)
  {
    edges += Distance(X[t[0]], X[t[1]]) + Distance(X[t[1]], X[t[2]]) + Distance(X[t[2]], X[t[0]]);
  }
  // Cells of two mean edges: a vertex star's box then spans 2-3 cells a side rather than 3-4,
  // fewer cells to look up for each clash check (a smoothing pass on the benchmark's fine liver:
  // 0.118 -> 0.110 s). No answer depends on the cell size or on the order of the listings.
  Grid.Reset(T.empty() ? 1.0 : 2.0 * edges / (3.0 * T.size()), 2 * T.size());
  Slots.resize(T.size());
  for (size_t t = 0; t < T.size(); ++t)
  {
    Slots[t].Bounds = TriangleBox({ X[T[t][0]], X[T[t][1]], X[T[t][2]] });
    Grid.Insert(static_cast<int>(t), Slots[t].Bounds);
  }
}

void EditableMesh::LogEdit(int t)
{
  if (InBlocks)
  {
    Visiting.Log->push_back(t);
    return;
  }
  SourceId = 0; // an edited copy is no longer a copy
  // A journal far longer than the mesh has no copy left that it could bring up to date more
  // cheaply than a whole copy: it starts anew, under a new identity (unlinking those copies).
  if (Journal.size() > 8 * T.size() + 4096)
  {
    Journal.clear();
    Id = NewMeshId();
  }
  Journal.push_back(t);
  if (EditedAll)
  {
    return;
  }
  Edited.push_back(t);
  if (Edited.size() > T.size())
  {
    EditedAll = true;
    Edited.clear();
  }
}

void EditableMesh::Unindex(int t)
{
  LogEdit(t);
  Grid.Remove(t, Slots[t].Bounds);
  Slots[t].Bounds = Box(); // covers no cell: a triangle born in this slot is listed anew
}

void EditableMesh::Reindex(int t)
{
  LogEdit(t);
  if (static_cast<size_t>(t) >= Slots.size())
  {
    Slots.resize(t + 1);
  }
  // Most edits move a triangle within the cells it was listed in: then only its box changes. A
  // new or unindexed slot's box is empty, so its triangle is listed anew.
  const Box moved = TriangleBox({ X[T[t][0]], X[T[t][1]], X[T[t][2]] });
  Box& bounds = Slots[t].Bounds;
  if (!Grid.SameCells(bounds, moved))
  {
    Grid.Remove(t, bounds);
    Grid.Insert(t, moved);
  }
  bounds = moved;
}

int EditableMesh::Clashes(const std::vector<std::array<int, 3>>& ids,
  const std::vector<std::array<Vec3, 3>>& corners,
  const std::vector<int>& replaced,
  int limit)
{
  const uint32_t replacing = ++ReplacedStamp;
  for (int t : replaced)
  {
    Slots[t].Replaced = replacing;
  }
  // One search over the box of all the new triangles (a vertex star's box spans few more cells
  // than one of its triangles'), each triangle met tested against the new ones it may touch.
  EditScratch& scratch = InBlocks ? *Visiting.Scratch : Scratch;
  std::vector<Box>& boxes = scratch.ClashBoxes;
  std::vector<TrianglePlane>& planes = scratch.ClashPlanes;
  boxes.resize(ids.size());
  planes.resize(ids.size());
  Box all;
  for (size_t i = 0; i < ids.size(); ++i)
  {
    boxes[i] = TriangleBox(corners[i]);
    planes[i] = PlaneOf(corners[i]);
    all.Add(boxes[i].Min);
    all.Add(boxes[i].Max);
  }
  int count = 0;
  const uint32_t query = ++QueryCounter;
  Grid.ForEachListed(all,
    [&](int g)
    {
      Slot& slot = Slots[g];
      if (count >= limit || slot.Queried == query)
      {
        return;
      }
      slot.Queried = query;
      if (slot.Replaced == replacing || !all.Overlaps(slot.Bounds))
      {
        return;
      }
      std::array<Vec3, 3> q;
      TrianglePlane plane;
      bool seen = false; // the triangle's corners and plane, taken at the first box it meets
      for (size_t i = 0; i < ids.size() && count < limit; ++i)
      {
        if (boxes[i].Overlaps(slot.Bounds))
        {
          if (!seen)
          {
            q = { X[T[g][0]], X[T[g][1]], X[T[g][2]] };
            plane = PlaneOf(q);
            seen = true;
          }
          count += TrianglesIntersect(ids[i], corners[i], planes[i], T[g], q, plane);
        }
      }
    });
  for (size_t i = 0; i < ids.size() && count < limit; ++i)
  {
    for (size_t j = i + 1; j < ids.size() && count < limit; ++j)
    {
      count += TrianglesIntersect(ids[i], corners[i], planes[i], ids[j], corners[j], planes[j]);
    }
  }
  return count;
}

bool EditableMesh::StaysClear(const std::vector<std::array<int, 3>>& ids,
  const std::vector<std::array<Vec3, 3>>& corners,
  const std::vector<int>& replaced)
{
  return this->Clashes(ids, corners, replaced, 1) == 0;
}

bool EditableMesh::ClashesLess(const std::vector<std::array<int, 3>>& ids,
  const std::vector<std::array<Vec3, 3>>& corners,
  const std::vector<int>& replaced,
  bool orAsMany)
{
  std::vector<std::array<int, 3>> oldIds;
  std::vector<std::array<Vec3, 3>> oldCorners;
  for (int t : replaced)
  {
    oldIds.push_back(T[t]);
    oldCorners.push_back({ X[T[t][0]], X[T[t][1]], X[T[t][2]] });
  }
  const int before = Clashes(oldIds, oldCorners, replaced, 1 << 20);
  const int after = Clashes(ids, corners, replaced, before + 1);
  return orAsMany ? after <= before : after < before;
}

int EditableMesh::Place(const Vec3& x, int hint, Vec3& p, Vec3& n) const
{
  Vec3 patchNormal;
  const VirtualGeometry::Location at = Geometry.Project(x, hint, p, patchNormal);
  n = Geometry.FrameNormal(at);
  return at.Triangle;
}

bool EditableMesh::EdgeTriangles(int a, int b, int& t1, int& c, int& t2, int& d) const
{
  t1 = t2 = c = d = -1;
  for (int t : Star[a])
  {
    const auto& f = T[t];
    for (int k = 0; k < 3; ++k)
    {
      if (f[k] == a && f[(k + 1) % 3] == b)
      {
        t1 = t;
        c = f[(k + 2) % 3];
      }
      else if (f[k] == b && f[(k + 1) % 3] == a)
      {
        t2 = t;
        d = f[(k + 2) % 3];
      }
    }
  }
  return t1 >= 0 && t2 >= 0;
}

bool EditableMesh::Faces(const Vec3& a,
  const Vec3& b,
  const Vec3& c,
  int ia,
  int ib,
  int ic,
  double cosMaxTurn) const
{
  // A triangle is unfolded when it faces the way the surface does at its corners.
  const Vec3 n = AreaVector(a, b, c);
  const double nn = Norm(n);
  if (!(nn > 1e-12 * (Norm2(b - a) + Norm2(c - a))))
  {
    return false;
  }
  const Vec3 surface = Normalized(Normal[ia] + Normal[ib] + Normal[ic]);
  if (Dot(n, surface) >= cosMaxTurn * nn)
  {
    return true;
  }
  // At a crease the smoothed normals at the corners split the difference between the sides:
  // the input triangle under the centroid says which way the surface faces there. (Only tried
  // where the first test fails, which away from creases is rare.)
  return Dot(n, InputNormalUnder((a + b + c) / 3.0, ia)) >= cosMaxTurn * nn;
}

Vec3 EditableMesh::InputNormalUnder(const Vec3& x, int near) const
{
  const int hint = static_cast<size_t>(near) < Hint.size() ? Hint[near] : -1;
  const VirtualGeometry::Location at = Geometry.Locate(x, hint);
  const auto& f = Geometry.Triangles()[at.Triangle];
  const auto& P = Geometry.Points();
  return Normalized(AreaVector(P[f[0]], P[f[1]], P[f[2]]));
}

double EditableMesh::Facing(const Vec3& a, const Vec3& b, const Vec3& c, int ia, int ib, int ic)
  const
{
  const Vec3 n = AreaVector(a, b, c);
  const double nn = Norm(n);
  if (!(nn > 1e-12 * (Norm2(b - a) + Norm2(c - a))))
  {
    return -2.0;
  }
  const Vec3 surface = Normalized(Normal[ia] + Normal[ib] + Normal[ic]);
  return std::max(Dot(n, surface), Dot(n, InputNormalUnder((a + b + c) / 3.0, ia))) / nn;
}

bool EditableMesh::StarStaysValid(int v,
  const Vec3& x,
  int skip1,
  int skip2,
  double cosMaxTurn,
  bool orNoWorse) const
{
  for (int t : Star[v])
  {
    if (t == skip1 || t == skip2)
    {
      continue;
    }
    Vec3 c[3] = { X[T[t][0]], X[T[t][1]], X[T[t][2]] };
    for (int k = 0; k < 3; ++k)
    {
      if (T[t][k] == v)
      {
        c[k] = x;
      }
    }
    const auto& f = T[t];
    if (!Faces(c[0], c[1], c[2], f[0], f[1], f[2], cosMaxTurn) &&
      !(orNoWorse &&
        Facing(c[0], c[1], c[2], f[0], f[1], f[2]) >=
          std::max(Facing(X[f[0]], X[f[1]], X[f[2]], f[0], f[1], f[2]), -1.0)))
    {
      return false;
    }
  }
  return true;
}

bool EditableMesh::Flip(int a, int b, double cosMaxTurn, bool orNoWorse)
{
  int t1, c, t2, d;
  if (!EdgeTriangles(a, b, t1, c, t2, d) || c == d || Star[a].size() <= 3 || Star[b].size() <= 3)
  {
    return false;
  }
  for (int t : Star[c])
  {
    const auto& f = T[t];
    if (f[0] == d || f[1] == d || f[2] == d)
    {
      return false; // cd is an edge already
    }
  }
  if (!Faces(X[a], X[d], X[c], a, d, c, cosMaxTurn) ||
    !Faces(X[b], X[c], X[d], b, c, d, cosMaxTurn))
  {
    // Let through (orNoWorse) when neither new triangle turns farther than the farther turned
    // of the two it replaces.
    const double was = std::max(
      std::min(Facing(X[a], X[b], X[c], a, b, c), Facing(X[b], X[a], X[d], b, a, d)), -1.0);
    if (!orNoWorse || Facing(X[a], X[d], X[c], a, d, c) < was ||
      Facing(X[b], X[c], X[d], b, c, d) < was)
    {
      return false;
    }
  }
  if (!StaysClear(
        { { a, d, c }, { b, c, d } }, { { X[a], X[d], X[c] }, { X[b], X[c], X[d] } }, { t1, t2 }))
  {
    return false;
  }
  T[t1] = { a, d, c };
  T[t2] = { b, c, d };
  Reindex(t1);
  Reindex(t2);
  Star[a].erase(std::find(Star[a].begin(), Star[a].end(), t2));
  Star[b].erase(std::find(Star[b].begin(), Star[b].end(), t1));
  Star[c].push_back(t2);
  Star[d].push_back(t1);
  return true;
}

int EditableMesh::Split(int a, int b, bool untangle)
{
  int t1, c, t2, d;
  if (!EdgeTriangles(a, b, t1, c, t2, d))
  {
    return -1;
  }
  Vec3 p, n;
  const int hint = this->Place((X[a] + X[b]) * 0.5, Hint[a], p, n);
  const int nv = static_cast<int>(X.size());
  const std::vector<std::array<int, 3>> ids = {
    { a, nv, c }, { b, nv, d }, { nv, b, c }, { nv, a, d }
  };
  const std::vector<std::array<Vec3, 3>> corners = {
    { X[a], p, X[c] }, { X[b], p, X[d] }, { p, X[b], X[c] }, { p, X[a], X[d] }
  };
  // The projection of the midpoint can land next to a corner (a patch over a sliver): the split
  // would make needles or zero-area triangles, which touch their neighbours.
  for (const auto& t : corners)
  {
    const auto angle = Angles(t[0], t[1], t[2]);
    if (std::min({ angle[0], angle[1], angle[2] }) < MinimumSplitAngle)
    {
      return -1;
    }
  }
  if (untangle ? !ClashesLess(ids, corners, { t1, t2 }) : !StaysClear(ids, corners, { t1, t2 }))
  {
    return -1;
  }
  X.push_back(p);
  Normal.push_back(n);
  Hint.push_back(hint);
  VertexDead.push_back(0);
  Star.emplace_back();
  Mark.push_back(0);
  const int v = nv;
  const int t3 = static_cast<int>(T.size()), t4 = t3 + 1;
  T[t1] = { a, v, c };
  T[t2] = { b, v, d };
  T.push_back({ v, b, c });
  T.push_back({ v, a, d });
  Dead.push_back(0);
  Dead.push_back(0);
  for (int t : { t1, t2, t3, t4 })
  {
    Reindex(t);
  }
  std::replace(Star[a].begin(), Star[a].end(), t2, t4);
  std::replace(Star[b].begin(), Star[b].end(), t1, t3);
  Star[c].push_back(t3);
  Star[d].push_back(t4);
  Star[v] = { t1, t2, t3, t4 };
  return v;
}

bool EditableMesh::Collapse(int a, int b, const Vec3& x, double cosMaxTurn, bool project)
{
  int t1, c, t2, d;
  if (!EdgeTriangles(a, b, t1, c, t2, d) || c == d)
  {
    return false;
  }
  // Link condition: a and b share exactly the neighbours c and d.
  std::vector<int> nb;
  Neighbours(b, nb);
  const uint32_t stamp = ++Stamp;
  for (int t : Star[a])
  {
    for (int v : T[t])
    {
      Mark[v] = stamp;
    }
  }
  int common = 0;
  for (int v : nb)
  {
    common += v != a && Mark[v] == stamp;
  }
  if (common != 2 || Star[c].size() <= 3 || Star[d].size() <= 3)
  {
    return false;
  }
  Vec3 p = x, n = Normal[a];
  const int hint = project ? this->Place(x, Hint[a], p, n) : Hint[a];
  const Vec3 normalA = Normal[a], normalB = Normal[b];
  Normal[a] = Normal[b] = n;
  const bool valid = StarStaysValid(a, p, t1, t2, cosMaxTurn, !project) &&
    StarStaysValid(b, p, t1, t2, cosMaxTurn, !project);
  Normal[a] = normalA;
  Normal[b] = normalB;
  if (!valid)
  {
    return false;
  }
  {
    std::vector<std::array<int, 3>> ids;
    std::vector<std::array<Vec3, 3>> corners;
    std::vector<int> replaced;
    for (int v : { a, b })
    {
      for (int t : Star[v])
      {
        replaced.push_back(t);
        if (t == t1 || t == t2)
        {
          continue;
        }
        std::array<int, 3> f = T[t];
        std::array<Vec3, 3> c3;
        for (int k = 0; k < 3; ++k)
        {
          if (f[k] == b)
          {
            f[k] = a;
          }
          c3[k] = f[k] == a ? p : X[f[k]];
        }
        ids.push_back(f);
        corners.push_back(c3);
      }
    }
    if (!StaysClear(ids, corners, replaced))
    {
      return false;
    }
  }
  for (int t : { t1, t2 })
  {
    Unindex(t);
    Dead[t] = 1;
    for (int v : T[t])
    {
      auto& s = Star[v];
      s.erase(std::remove(s.begin(), s.end(), t), s.end());
    }
  }
  for (int t : Star[b])
  {
    for (int& v : T[t])
    {
      if (v == b)
      {
        v = a;
      }
    }
    Star[a].push_back(t);
  }
  Star[b].clear();
  VertexDead[b] = 1;
  X[a] = p;
  Normal[a] = n;
  Hint[a] = hint;
  for (int t : Star[a])
  {
    Reindex(t);
  }
  return true;
}

bool EditableMesh::Move(int v, const Vec3& x, double cosMaxTurn, bool untangle, bool orNoWorse)
{
  Vec3 p, n;
  const int hint = this->Place(x, Hint[v], p, n);
  return this->MoveTo(v, p, n, hint, cosMaxTurn, untangle, orNoWorse);
}

bool EditableMesh::Displace(int v, const Vec3& x, double cosMaxTurn)
{
  return this->MoveTo(v, x, Normal[v], Hint[v], cosMaxTurn, false, true);
}

double EditableMesh::OffSurface(int v, const Vec3& x) const
{
  Vec3 p, n;
  this->Place(x, Hint[v], p, n);
  return Distance(p, x);
}

bool EditableMesh::MoveTo(int v,
  const Vec3& p,
  const Vec3& n,
  int hint,
  double cosMaxTurn,
  bool untangle,
  bool orNoWorse)
{
  const Vec3 old = Normal[v];
  Normal[v] = n;
  if (!StarStaysValid(v, p, -1, -1, cosMaxTurn, orNoWorse))
  {
    Normal[v] = old;
    return false;
  }
  {
    EditScratch& scratch = InBlocks ? *Visiting.Scratch : Scratch;
    std::vector<std::array<int, 3>>& ids = scratch.MoveIds;
    std::vector<std::array<Vec3, 3>>& corners = scratch.MoveCorners;
    ids.clear();
    corners.clear();
    for (int t : Star[v])
    {
      std::array<Vec3, 3> c3;
      for (int k = 0; k < 3; ++k)
      {
        c3[k] = T[t][k] == v ? p : X[T[t][k]];
      }
      ids.push_back(T[t]);
      corners.push_back(c3);
    }
    if (InBlocks && !WithinBlock(corners, Star[v]))
    {
      Visiting.Deferred = true;
      Normal[v] = old;
      return false;
    }
    // Untangling accepts a move that leaves fewer intersections than before, not only none.
    if (untangle ? !ClashesLess(ids, corners, Star[v]) : !StaysClear(ids, corners, Star[v]))
    {
      Normal[v] = old;
      return false;
    }
  }
  X[v] = p;
  Normal[v] = n;
  Hint[v] = hint;
  for (int t : Star[v])
  {
    Reindex(t);
  }
  return true;
}

std::vector<int> EditableMesh::Grown(const std::vector<int>& region) const
{
  std::vector<int> out = region;
  for (int t : region)
  {
    for (int v : T[t])
    {
      out.insert(out.end(), Star[v].begin(), Star[v].end());
    }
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
    return nn > 1e-12 * (Norm2(X[y] - X[x]) + Norm2(X[z] - X[x])) && Norm(side) > 0 &&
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

int EditableMesh::Nearest(const Vec3& x, double radius, Vec3& closest)
{
  Box box;
  box.Add(x - Vec3{ radius, radius, radius });
  box.Add(x + Vec3{ radius, radius, radius });
  int best = -1;
  double bestDistance = radius * radius;
  const uint32_t query = ++QueryCounter;
  Grid.ForEachListed(box,
    [&](int t)
    {
      Slot& slot = Slots[t];
      if (slot.Queried == query)
      {
        return;
      }
      slot.Queried = query;
      // A triangle whose box is farther than the best cannot beat it. Ties go to the lowest id, so
      // the answer does not hang on the order the grid lists triangles in (where x is nearest to a
      // vertex or an edge, the triangles around it tie).
      if (BoxDistance2(x, slot.Bounds) > bestDistance)
      {
        return;
      }
      const Vec3 &a = X[T[t][0]], &b = X[T[t][1]], &c = X[T[t][2]];
      double u, v, w;
      const double d = ClosestPointOnTriangle(x, a, b, c, u, v, w);
      if (d < bestDistance || (d == bestDistance && best >= 0 && t < best))
      {
        bestDistance = d;
        best = t;
        closest = a * u + b * v + c * w;
      }
    });
  return best;
}

int EditableMesh::TriangleWithin(const Vec3& x, double radius, int first) const
{
  const double radius2 = radius * radius;
  if (first >= 0 && first < static_cast<int>(T.size()) && !Dead[first])
  {
    double u, v, w;
    const auto& f = T[first];
    if (ClosestPointOnTriangle(x, X[f[0]], X[f[1]], X[f[2]], u, v, w) < radius2)
    {
      return first;
    }
  }
  Box box;
  box.Add(x - Vec3{ radius, radius, radius });
  box.Add(x + Vec3{ radius, radius, radius });
  int found = -1;
  Grid.ForEachListed(box,
    [&](int t)
    {
      if (found >= 0 || BoxDistance2(x, Slots[t].Bounds) >= radius2)
      {
        return;
      }
      double u, v, w;
      if (ClosestPointOnTriangle(x, X[T[t][0]], X[T[t][1]], X[T[t][2]], u, v, w) < radius2)
      {
        found = t;
      }
    });
  return found;
}

double EditableMesh::Clearance(int v, const Vec3& x, double radius, int w) const
{
  Box box;
  box.Add(x - Vec3{ radius, radius, radius });
  box.Add(x + Vec3{ radius, radius, radius });
  if (InBlocks && !Visiting.Reach.Contains(box))
  {
    Visiting.Deferred = true;
    return radius;
  }
  double nearest2 = radius * radius;
  Grid.ForEachListed(box,
    [&](int t)
    {
      const auto& f = T[t];
      if (f[0] == v || f[1] == v || f[2] == v ||
        (w >= 0 && (f[0] == w || f[1] == w || f[2] == w)) ||
        BoxDistance2(x, Slots[t].Bounds) >= nearest2)
      {
        return;
      }
      double a, b, c;
      nearest2 = std::min(nearest2, ClosestPointOnTriangle(x, X[f[0]], X[f[1]], X[f[2]], a, b, c));
    });
  return std::sqrt(nearest2);
}

EditableMesh::EditableMesh(const EditableMesh& other)
  : Geometry(other.Geometry)
{
  this->CopyAll(other);
}

void EditableMesh::CopyAll(const EditableMesh& other)
{
  X = other.X;
  Normal = other.Normal;
  Hint = other.Hint;
  T = other.T;
  Dead = other.Dead;
  VertexDead = other.VertexDead;
  Star = other.Star;
  Grid = other.Grid;
  Slots = other.Slots;
  QueryCounter = other.QueryCounter.load();
  ReplacedStamp = other.ReplacedStamp.load();
  Mark = other.Mark;
  Stamp = other.Stamp.load();
  EditedAll = true;
  Edited.clear();
  // A new identity: copies of this mesh made before are copies of another state.
  Id = NewMeshId();
  Journal.clear();
  SourceId = other.Id;
  SourceAt = other.Journal.size();
}

void EditableMesh::CopyTouched(const EditableMesh& other, const int* touched, size_t count)
{
  const size_t nt = other.T.size(), nv = other.X.size();
  const size_t oldTriangles = T.size(), oldVertices = X.size();
  TouchMark.resize(std::max({ TouchMark.size(), oldTriangles, nt }), 0);
  ++TouchStamp;
  std::vector<int> triangles, vertices;
  auto touch = [&](int t)
  {
    // (A triangle logged before its mesh was cut back exists in neither now.)
    if (static_cast<size_t>(t) < TouchMark.size() && TouchMark[t] != TouchStamp)
    {
      TouchMark[t] = TouchStamp;
      triangles.push_back(t);
    }
  };
  for (size_t i = 0; i < count; ++i)
  {
    touch(touched[i]);
  }
  // Born in either since they last agreed: logged too, but taken whatever the log says.
  for (size_t t = std::min(oldTriangles, nt); t < std::max(oldTriangles, nt); ++t)
  {
    touch(static_cast<int>(t));
  }
  for (int t : triangles)
  {
    if (static_cast<size_t>(t) < oldTriangles)
    {
      vertices.insert(vertices.end(), T[t].begin(), T[t].end());
    }
    if (static_cast<size_t>(t) < nt)
    {
      vertices.insert(vertices.end(), other.T[t].begin(), other.T[t].end());
    }
  }
  for (size_t v = oldVertices; v < nv; ++v)
  {
    vertices.push_back(static_cast<int>(v));
  }
  std::sort(vertices.begin(), vertices.end());
  vertices.erase(std::unique(vertices.begin(), vertices.end()), vertices.end());

  // Triangles: those beyond the other's count leave the index, the rest take its state.
  for (int t : triangles)
  {
    if (static_cast<size_t>(t) >= nt)
    {
      Grid.Remove(t, Slots[t].Bounds);
    }
  }
  T.resize(nt);
  Dead.resize(nt);
  Slots.resize(nt); // a new slot's box is empty: listed nowhere yet
  for (int t : triangles)
  {
    if (static_cast<size_t>(t) >= nt)
    {
      continue;
    }
    T[t] = other.T[t];
    Dead[t] = other.Dead[t];
    const Box& to = other.Slots[t].Bounds;
    Box& bounds = Slots[t].Bounds;
    if (!Grid.SameCells(bounds, to))
    {
      Grid.Remove(t, bounds);
      Grid.Insert(t, to);
    }
    bounds = to;
  }
  X.resize(nv);
  Normal.resize(nv);
  Hint.resize(nv);
  VertexDead.resize(nv);
  Star.resize(nv);
  Mark.resize(nv, 0);
  for (int v : vertices)
  {
    if (static_cast<size_t>(v) < nv)
    {
      X[v] = other.X[v];
      Normal[v] = other.Normal[v];
      Hint[v] = other.Hint[v];
      VertexDead[v] = other.VertexDead[v];
      Star[v] = other.Star[v];
    }
  }
  // Logged as edited, for the copies of this mesh and for the figures kept per triangle (which
  // skip the triangles past the end of a cut mesh). This mesh is no longer a copy of its
  // source, unless the caller says it is.
  for (int t : triangles)
  {
    LogEdit(t);
  }
}

void EditableMesh::CopyStateFrom(const EditableMesh& other)
{
  // Copying costs about as much per logged edit as a whole copy per triangle: past a quarter
  // of the triangles, the whole copy is the cheaper.
  const size_t cheaper = std::max(T.size(), other.T.size()) / 4;
  if (SourceId == other.Id && other.Journal.size() - SourceAt <= cheaper)
  {
    // This mesh is an unedited copy of the other: take what the other edited since.
    this->CopyTouched(other, other.Journal.data() + SourceAt, other.Journal.size() - SourceAt);
    SourceId = other.Id;
    SourceAt = other.Journal.size();
  }
  else if (other.SourceId == Id && Journal.size() - other.SourceAt <= cheaper)
  {
    // The other is an unedited copy of this mesh: undo what this mesh edited since (taken out of
    // the journal first, which the copy appends to as it logs).
    const std::vector<int> since(Journal.begin() + other.SourceAt, Journal.end());
    this->CopyTouched(other, since.data(), since.size());
    other.SourceAt = Journal.size();
  }
  else
  {
    this->CopyAll(other);
  }
}

void EditableMesh::Restore(int v, const Vec3& x, const Vec3& normal, int hint)
{
  X[v] = x;
  Normal[v] = normal;
  Hint[v] = hint;
  for (int t : Star[v])
  {
    Reindex(t);
  }
}

void EditableMesh::Neighbours(int v, std::vector<int>& out) const
{
  out.clear();
  const uint32_t stamp = ++Stamp;
  Mark[v] = stamp;
  for (int t : Star[v])
  {
    for (int u : T[t])
    {
      if (Mark[u] != stamp)
      {
        Mark[u] = stamp;
        out.push_back(u);
      }
    }
  }
}

std::vector<std::array<int, 3>> EditableMesh::LiveTriangles() const
{
  std::vector<std::array<int, 3>> out;
  out.reserve(T.size());
  for (size_t t = 0; t < T.size(); ++t)
  {
    if (!Dead[t])
    {
      out.push_back(T[t]);
    }
  }
  return out;
}
}

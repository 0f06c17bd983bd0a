#include "RAEditableMesh.h"
#include "RAMeshTopology.h"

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
  // fewer cells to look up for each clash check. No answer depends on the cell size or on the
  // order of the listings.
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
  if (IsDegenerate(n, a, b, c))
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
  if (IsDegenerate(n, a, b, c))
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
  // The link condition, and both far corners keep more than three neighbours.
  const auto starOf = [this](int v)
  {
    return [this, v](auto&& f)
    {
      for (int t : Star[v])
      {
        f(t);
      }
    };
  };
  if (!LinkConditionHolds(
        a, b, 2, starOf(a), starOf(b), [this](int t) { return T[t]; }, Mark, Stamp) ||
    Star[c].size() <= 3 || Star[d].size() <= 3)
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

#include "RAAdvancingFront.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <queue>

namespace ra
{
namespace
{

/// Hashed uniform grid of points (the front's vertices).
class PointGrid
{
public:
  explicit PointGrid(double cell)
    : Inverse(1.0 / cell)
  {
  }
  void Insert(int id, const Vec3& x) { Cells[CellOf(x)].push_back(id); }
  void Remove(int id, const Vec3& x)
  {
    if (std::vector<int>* listed = Cells.Find(CellOf(x)))
    {
      auto& c = *listed;
      auto f = std::find(c.begin(), c.end(), id);
      if (f != c.end())
      {
        *f = c.back();
        c.pop_back();
      }
    }
  }
  template<typename F>
  void Query(const Vec3& x, double r, F&& f) const
  {
    const int64_t lo[3] = { Floor(x.X - r), Floor(x.Y - r), Floor(x.Z - r) };
    const int64_t hi[3] = { Floor(x.X + r), Floor(x.Y + r), Floor(x.Z + r) };
    for (int64_t z = lo[2]; z <= hi[2]; ++z)
      for (int64_t y = lo[1]; y <= hi[1]; ++y)
        for (int64_t i = lo[0]; i <= hi[0]; ++i)
        {
          if (const std::vector<int>* listed = Cells.Find(CellKey(i, y, z)))
          {
            for (int id : *listed)
            {
              f(id);
            }
          }
        }
  }

private:
  int64_t Floor(double v) const { return static_cast<int64_t>(std::floor(v * Inverse)); }
  uint64_t CellOf(const Vec3& x) const { return CellKey(Floor(x.X), Floor(x.Y), Floor(x.Z)); }
  double Inverse;
  CellTable Cells;
};

/// The box of a 2-D segment.
struct Box2
{
  Box2(const double* p, const double* q)
    : Lo{ std::min(p[0], q[0]), std::min(p[1], q[1]) }
    , Hi{ std::max(p[0], q[0]), std::max(p[1], q[1]) }
  {
  }
  bool Meets(const Box2& o) const
  {
    return Lo[0] <= o.Hi[0] && o.Lo[0] <= Hi[0] && Lo[1] <= o.Hi[1] && o.Lo[1] <= Hi[1];
  }
  double Lo[2], Hi[2];
};

/// 2-D segment crossing (proper, endpoints excluded).
bool Cross2D(const double* p, const double* q, const double* r, const double* s)
{
  auto orient = [](const double* a, const double* b, const double* c)
  { return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]); };
  const double d1 = orient(r, s, p), d2 = orient(r, s, q), d3 = orient(p, q, r),
               d4 = orient(p, q, s);
  return ((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0));
}

class Front
{
public:
  Front(const VirtualGeometry& geometry, const SizingField& sizing, int seedChoice)
    : SeedChoice(seedChoice)
    , Geometry(geometry)
    , Sizing(sizing)
    , Grid(sizing.Maximum())
  {
    MeshGrid.Reset(sizing.Maximum(), 1024);
  }

  bool Run(std::vector<Vec3>& points,
    std::vector<std::array<int, 3>>& triangles,
    std::vector<int>& locations,
    std::string& why)
  {
    // Expected size, for a guard against endless loops.
    const double expected = Sizing.ExpectedTriangles(Geometry);
    // A front that completes takes under twice as many steps as the expected triangle count; one
    // not done after four times is stuck in places.
    const size_t limit = static_cast<size_t>(4 * expected) + 1000;
    // A front that completes makes fewer triangles than expected (0.89-0.98 of the count, 22
    // fronts over 11 cases, uniform or graded); one past 1.3 times is laying triangles over its
    // own, and each step costs more as they pile up (graded edges on the bowel: 123k triangles
    // where 35k were expected, 2 minutes lost).
    TriangleLimit = static_cast<size_t>(1.3 * expected) + 1000;
    size_t steps = 0;
    // One front per connected part of the surface (two lungs, a kidney and its cyst...).
    const auto& neighbours = Geometry.Neighbours();
    std::vector<char> reached(neighbours.size(), 0);
    for (size_t first = 0; first < neighbours.size() && steps < limit; ++first)
    {
      if (reached[first])
      {
        continue;
      }
      std::vector<int> stack = { static_cast<int>(first) }, part;
      reached[first] = 1;
      while (!stack.empty())
      {
        const int t = stack.back();
        stack.pop_back();
        part.push_back(t);
        for (int u : neighbours[t])
        {
          if (u >= 0 && !reached[u])
          {
            reached[u] = 1;
            stack.push_back(u);
          }
        }
      }
      // Another try starts elsewhere in the part (fronts then meet elsewhere).
      this->Seed(part[(static_cast<size_t>(SeedChoice) * 7919u) % part.size()]);
      this->Grow(limit, steps);
    }
    this->CloseSmallLoops();
    points = X;
    triangles = T;
    locations = Hint;
    if (AliveEdges > 0)
    {
      why =
        steps >= limit ? "the front kept growing past the expected size" : "the front got stuck";
      return false;
    }
    return true;
  }

  /// Advances the front from its seed until it is closed or stuck.
  void Grow(size_t limit, size_t& steps)
  {
    Desperate = false;
    std::vector<int> parked;
    size_t trianglesAtPark = 0;
    while (steps++ < limit)
    {
      if (T.size() > TriangleLimit)
      {
        steps = limit;
        break;
      }
      if (Queue.empty())
      {
        // Edges that failed every attempt wait until the rest of the front has moved on; they
        // get another round as long as the front keeps growing.
        if (parked.empty())
        {
          break;
        }
        if (T.size() == trianglesAtPark)
        {
          // No progress even with relaxed rules: what is left are small, awkward holes. Close
          // them with their own front edges (ear by ear); the quality improvement reshapes them.
          if (Desperate)
          {
            break;
          }
          Desperate = true;
        }
        trianglesAtPark = T.size();
        for (int e : parked)
        {
          if (Edges[e].Alive)
          {
            Edges[e].Attempts = Relaxed;
            Queue.push({ -Length(e), e });
          }
        }
        parked.clear();
        continue;
      }
      const auto top = Queue.top();
      Queue.pop();
      const int e = top.second;
      if (!Edges[e].Alive)
      {
        continue;
      }
      if (!this->Advance(e))
      {
        if (++Edges[e].Attempts > MaxAttempts)
        {
          parked.push_back(e);
          continue;
        }
        // Retry later, after the shorter edges around it.
        Queue.push({ -Length(e) * (1 + Edges[e].Attempts), e });
      }
    }
  }

private:
  /// Attempts 0-2 use the normal rules with a shrinking ideal size, 3-5 relaxed shape rules.
  static constexpr int Relaxed = 3, MaxAttempts = 5;

  struct FrontEdge
  {
    int A, B;
    int Attempts = 0;
    bool Alive = true;
  };

  double Length(int e) const { return Distance(X[Edges[e].A], X[Edges[e].B]); }

  /// The live front edge from a to b, or -1.
  int FrontEdgeId(int a, int b) const
  {
    for (int e : Out[a])
    {
      if (Edges[e].B == b)
      {
        return e;
      }
    }
    return -1;
  }

  /// Is the directed edge a-b one of a triangle's made so far?
  bool HasMeshEdge(int a, int b) const
  {
    return std::find(MeshOut[a].begin(), MeshOut[a].end(), b) != MeshOut[a].end();
  }

  int NewVertex(const Vec3& p, const Vec3& n, int hint)
  {
    X.push_back(p);
    N.push_back(n);
    Hint.push_back(hint);
    Size.push_back(Sizing.At(hint));
    Out.emplace_back();
    In.emplace_back();
    MeshOut.emplace_back();
    Around.emplace_back();
    OnFront.push_back(0);
    return static_cast<int>(X.size() - 1);
  }

  void AddFrontEdge(int a, int b)
  {
    const int e = static_cast<int>(Edges.size());
    Edges.push_back({ a, b });
    EdgeStamp.push_back(0);
    Out[a].push_back(e);
    In[b].push_back(e);
    ++AliveEdges;
    for (int v : { a, b })
    {
      if (!OnFront[v])
      {
        OnFront[v] = 1;
        Grid.Insert(v, X[v]);
      }
    }
    Queue.push({ -Length(e), e });
  }

  void RemoveFrontEdge(int e)
  {
    FrontEdge& f = Edges[e];
    f.Alive = false;
    auto drop = [e](std::vector<int>& list) { list.erase(std::find(list.begin(), list.end(), e)); };
    drop(Out[f.A]);
    drop(In[f.B]);
    --AliveEdges;
    for (int v : { f.A, f.B })
    {
      if (Out[v].empty() && In[v].empty() && OnFront[v])
      {
        OnFront[v] = 0;
        Grid.Remove(v, X[v]);
      }
    }
  }

  void Seed(int triangle)
  {
    // The first triangle: around the centroid of a flat triangle, lifted onto the patch.
    const auto& t0 = Geometry.Triangles()[triangle];
    const Vec3 c =
      (Geometry.Points()[t0[0]] + Geometry.Points()[t0[1]] + Geometry.Points()[t0[2]]) / 3.0;
    Vec3 p0, n0;
    const auto at0 = Geometry.Project(c, triangle, p0, n0);
    const int h0 = at0.Triangle;
    n0 = Geometry.FrameNormal(at0);
    Vec3 t1 = Normalized(Cross(n0, std::abs(n0.X) < 0.9 ? Vec3(1, 0, 0) : Vec3(0, 1, 0)));
    const Vec3 t2 = Cross(n0, t1);
    int ids[3];
    for (int k = 0; k < 3; ++k)
    {
      const double a = 2 * M_PI * k / 3.0;
      Vec3 p, n;
      const auto at = Geometry.Project(
        p0 + (t1 * std::cos(a) + t2 * std::sin(a)) * (Sizing.At(at0) / std::sqrt(3.0)), h0, p, n);
      ids[k] = NewVertex(p, Geometry.FrameNormal(at), at.Triangle);
    }
    this->AddTriangle(ids[0], ids[1], ids[2]);
    AddFrontEdge(ids[0], ids[1]);
    AddFrontEdge(ids[1], ids[2]);
    AddFrontEdge(ids[2], ids[0]);
  }

  void AddTriangle(int a, int b, int c)
  {
    MeshGrid.Insert(static_cast<int>(T.size()), TriangleBox({ X[a], X[b], X[c] }));
    MeshStamp.push_back(0);
    T.push_back({ a, b, c });
    MeshOut[a].push_back(b);
    MeshOut[b].push_back(c);
    MeshOut[c].push_back(a);
    Around[a].push_back({ b, c });
    Around[b].push_back({ c, a });
    Around[c].push_back({ a, b });
  }

  /// Would a triangle closing the free wedge at w between front edges x->w and w->y join the fan
  /// of w's triangles that runs from y round to x to itself, while w has other triangles? That
  /// pinches w (two fans meeting at a point), which no later triangle mends: the front's mesh
  /// would not be a manifold.
  bool Pinches(int w, int x, int y) const
  {
    // w's triangles (w, p, q), each the next across edge w-p from the one ending in p.
    const auto& around = Around[w];
    int v = y;
    size_t fan = 0;
    for (; fan < around.size(); ++fan)
    {
      const auto next = std::find_if(
        around.begin(), around.end(), [v](const std::pair<int, int>& pq) { return pq.first == v; });
      if (next == around.end())
      {
        break;
      }
      v = next->second;
    }
    return v == x && fan < around.size();
  }

  /// Tangent-plane frame at the edge being advanced.
  struct Frame
  {
    Vec3 M, U, V, Nrm; // origin, along the edge, toward the unmeshed side, normal
    void To2D(const Vec3& x, double* out) const
    {
      const Vec3 d = x - M;
      out[0] = Dot(d, U);
      out[1] = Dot(d, V);
    }
  };

  /// Can triangle (b, a, c) be added, with c at \a pc (c < 0: a new point)?
  bool Valid(const Frame& f, int a, int b, int c, const Vec3& pc, const Vec3& nc, double reach)
  {
    const Vec3 n = AreaVector(X[b], X[a], pc);
    const double nn = Norm(n);
    // New edges a-c and c-b that are front edges already close the loop there.
    const bool closesAC = c >= 0 && (FrontEdgeId(c, a) >= 0);
    const bool closesCB = c >= 0 && (FrontEdgeId(b, c) >= 0);
    // A front that touches itself at a vertex runs through it twice, and three of its edges can
    // make a loop there that is not one: closing it would pinch the vertex.
    if ((closesCB && Pinches(b, a, c)) || (closesAC && Pinches(a, c, b)) ||
      (closesAC && closesCB && Pinches(c, b, a)))
    {
      return false;
    }
    if (closesAC && closesCB)
    {
      // The last triangle of a front loop: the connectivity leaves no choice, whatever its
      // shape; the quality improvement reshapes it.
      return true;
    }
    if (Desperate)
    {
      if (HasMeshEdge(a, c) || HasMeshEdge(c, b))
      {
        return false;
      }
      // A small loop left folded over itself is closed by its connectivity alone.
      if (this->LoopLength(a) <= 16)
      {
        return true;
      }
      if (!(nn > 0) || Dot(n, f.Nrm) < -0.5 * nn)
      {
        return false;
      }
    }
    else if (!(nn > 0) || Dot(n, f.Nrm) < 0.3 * nn || Dot(n, nc) < 0.0)
    {
      return false;
    }
    const auto angle = Angles(X[b], X[a], pc);
    const double minAngle = std::min({ angle[0], angle[1], angle[2] });
    const bool relaxed = Attempts >= Relaxed;
    if (!Desperate && minAngle < (c < 0 ? (relaxed ? 0.1 : 0.35) : (relaxed ? 0.03 : 0.17)))
    {
      return false;
    }

    // The directed edges the triangle adds must be new to the mesh.
    if (c >= 0 && (HasMeshEdge(a, c) || HasMeshEdge(c, b) || HasMeshEdge(b, a)))
    {
      return false;
    }
    double A[2], B[2], C[2];
    f.To2D(X[a], A);
    f.To2D(X[b], B);
    f.To2D(pc, C);
    // New edges must run along the surface: an edge whose middle is off the surface jumps a gap
    // between two parts of the organ (the front would join them at a vertex).
    {
      auto offSurface = [&](const Vec3& p, const Vec3& q)
      {
        const Vec3 mid = (p + q) * 0.5;
        const auto at = Geometry.Locate(mid, Hint[a]);
        const auto& t = Geometry.Triangles()[at.Triangle];
        const auto& P = Geometry.Points();
        const Vec3 onFlat = P[t[0]] * at.U + P[t[1]] * at.V + P[t[2]] * at.W;
        return Distance(onFlat, mid) > 0.25 * Distance(p, q) + 0.1 * Geometry.MeanEdgeLength();
      };
      if ((!closesAC && offSurface(X[a], pc)) || (!closesCB && offSurface(pc, X[b])))
      {
        return false;
      }
    }
    // In space: the new triangle may not cut through the mesh made so far, and a new point may
    // not land close to it (which is how fronts sliding over each other at sharp bends show).
    {
      const std::array<int, 3> ids = { b, a, c >= 0 ? c : -2 };
      const std::array<Vec3, 3> corners = { X[b], X[a], pc };
      const TrianglePlane plane = PlaneOf(corners);
      Box box = TriangleBox(corners);
      const double clearance = (relaxed ? 0.2 : 0.35) * reach;
      if (c < 0)
      {
        box.Add(pc - Vec3(clearance, clearance, clearance));
        box.Add(pc + Vec3(clearance, clearance, clearance));
      }
      bool hit = false;
      MeshGrid.Query(box,
        MeshStamp,
        MeshCounter,
        [&](int g)
        {
          if (hit)
          {
            return;
          }
          const auto& t = T[g];
          const std::array<Vec3, 3> q = { X[t[0]], X[t[1]], X[t[2]] };
          if (TrianglesIntersect(ids, corners, plane, t, q, PlaneOf(q)))
          {
            hit = true;
          }
          else if (c < 0 && t[0] != a && t[1] != a && t[2] != a && t[0] != b && t[1] != b &&
            t[2] != b)
          {
            double u, v, w;
            hit = ClosestPointOnTriangle(pc, q[0], q[1], q[2], u, v, w) < clearance * clearance;
          }
        });
      if (hit)
      {
        return false;
      }
    }
    if (Desperate)
    {
      return true;
    }
    // Nearby front vertices of the same sheet, and their edges: an edge met from both its ends
    // is tested once, and only against a new edge whose box in the plane its own box meets (a
    // proper crossing needs both).
    bool ok = true;
    const double sheet = reach;
    ++EdgeCounter;
    const Box2 ac(A, C), cb(C, B);
    Grid.Query(f.M,
      2 * reach,
      [&](int v)
      {
        if (!ok || v == a || v == b || v == c || std::abs(Dot(X[v] - f.M, f.Nrm)) > sheet ||
          Dot(N[v], f.Nrm) < 0)
        {
          return;
        }
        double P[2];
        f.To2D(X[v], P);
        // Inside the new triangle?
        auto side = [](const double* p, const double* q, const double* r)
        { return (q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0]); };
        const double s1 = side(B, A, P), s2 = side(A, C, P), s3 = side(C, B, P);
        if ((s1 < 0 && s2 < 0 && s3 < 0) || (s1 > 0 && s2 > 0 && s3 > 0))
        {
          ok = false;
          return;
        }
        // A new point must keep clear of other front vertices.
        if (c < 0 && Distance(X[v], pc) < (relaxed ? 0.25 : 0.45) * reach)
        {
          ok = false;
          return;
        }
        for (const std::vector<int>* list : { &Out[v], &In[v] })
        {
          for (int e : *list)
          {
            if (EdgeStamp[e] == EdgeCounter)
            {
              continue;
            }
            EdgeStamp[e] = EdgeCounter;
            const int p = Edges[e].A, q = Edges[e].B;
            double Pp[2], Qq[2];
            f.To2D(X[p], Pp);
            f.To2D(X[q], Qq);
            const Box2 pq(Pp, Qq);
            // New edges a-c and c-b (unless they are front edges already, about to be closed)
            // against front edge p-q; edges with a shared endpoint do not cross.
            if ((!closesAC && p != a && q != a && p != c && q != c && ac.Meets(pq) &&
                  Cross2D(A, C, Pp, Qq)) ||
              (!closesCB && p != b && q != b && p != c && q != c && cb.Meets(pq) &&
                Cross2D(C, B, Pp, Qq)))
            {
              ok = false;
              return;
            }
          }
        }
      });
    return ok;
  }

  /// Edges of the front loop through vertex a (following first out-edges), up to 64.
  int LoopLength(int a) const
  {
    int v = a, n = 0;
    do
    {
      if (Out[v].empty())
      {
        return 64;
      }
      v = Edges[Out[v][0]].B;
    } while (v != a && ++n < 64);
    return n + 1;
  }

  /// Leftover front loops of a few edges, which no ear closes without repeating a mesh edge (both
  /// diagonals of a quadrilateral taken already), are closed by a fan around a new vertex: new
  /// edges only, so the mesh stays a closed manifold, whatever the fan's shape; the improvement
  /// then reshapes it and untangles it.
  void CloseSmallLoops()
  {
    for (size_t e = 0; e < Edges.size() && AliveEdges > 0; ++e)
    {
      if (!Edges[e].Alive)
      {
        continue;
      }
      std::vector<int> loop = { static_cast<int>(e) };
      bool closed = false;
      while (loop.size() <= 12)
      {
        const int v = Edges[loop.back()].B;
        if (Out[v].size() != 1 || In[v].size() != 1)
        {
          break; // a pinched loop: its vertices have more than one way on
        }
        if (Out[v][0] == loop.front())
        {
          closed = true;
          break;
        }
        loop.push_back(Out[v][0]);
      }
      if (!closed || loop.size() < 3)
      {
        continue;
      }
      Vec3 centre;
      for (int x : loop)
      {
        centre += X[Edges[x].A];
      }
      Vec3 p, n;
      const auto at =
        Geometry.Project(centre / static_cast<double>(loop.size()), Hint[Edges[loop[0]].A], p, n);
      const int c = NewVertex(p, Geometry.FrameNormal(at), at.Triangle);
      for (int x : loop)
      {
        const int a = Edges[x].A, b = Edges[x].B;
        RemoveFrontEdge(x);
        AddTriangle(b, a, c);
      }
    }
  }

  /// Unmeshed angle at b between front edges a->b and b->y.
  double AngleAt(int b, int a, int y, const Vec3& n) const
  {
    const Vec3 u1 = X[a] - X[b], u2 = X[y] - X[b];
    double t = std::atan2(Dot(Cross(u1, u2), n), Dot(u1, u2));
    return t < 0 ? t + 2 * M_PI : t;
  }

  void Connect(int e, int a, int b, int c)
  {
    RemoveFrontEdge(e);
    AddTriangle(b, a, c);
    if (const int ca = FrontEdgeId(c, a); ca >= 0)
    {
      RemoveFrontEdge(ca);
    }
    else
    {
      AddFrontEdge(a, c);
    }
    if (const int bc = FrontEdgeId(b, c); bc >= 0)
    {
      RemoveFrontEdge(bc);
    }
    else
    {
      AddFrontEdge(c, b);
    }
  }

  bool Advance(int e)
  {
    const int a = Edges[e].A, b = Edges[e].B;
    const double L = Distance(X[a], X[b]);
    Frame f;
    f.M = (X[a] + X[b]) * 0.5;
    f.Nrm = Normalized(N[a] + N[b]);
    f.U = (X[b] - X[a]) / L;
    f.V = Normalized(Cross(f.U, f.Nrm));
    f.U = Normalized(Cross(f.Nrm, f.V));
    Attempts = Edges[e].Attempts;
    const double shrink = std::pow(0.8, Attempts % Relaxed);
    const double rho = std::clamp(0.5 * (Size[a] + Size[b]) * shrink, 0.55 * L, 2.0 * L);
    const double reach = std::max(rho, L);

    // Candidates: the neighbouring front vertices when the front turns sharply, then front
    // vertices near the ideal point, then the ideal point itself.
    struct Candidate
    {
      double Score;
      int Vertex;
    };
    std::vector<Candidate> candidates;
    const double sharp = Desperate ? 2 * M_PI : M_PI * 100.0 / 180.0;
    for (int x : In[a])
    {
      const int v = Edges[x].A;
      const double angle = AngleAt(a, v, b, f.Nrm); // x-a-b, on the free side
      if (v != b && angle < sharp)
      {
        candidates.push_back({ angle, v });
      }
    }
    for (int y : Out[b])
    {
      const int v = Edges[y].B;
      const double angle = AngleAt(b, a, v, f.Nrm);
      if (v != a && angle < sharp)
      {
        candidates.push_back({ angle, v });
      }
    }
    std::sort(candidates.begin(),
      candidates.end(),
      [](const Candidate& p, const Candidate& q) { return p.Score < q.Score; });
    // The first of \a list (best first) that makes a valid triangle over edge e, connected.
    auto connectFirstValid = [&](const std::vector<Candidate>& list)
    {
      for (const Candidate& c : list)
      {
        if (Valid(f, a, b, c.Vertex, X[c.Vertex], N[c.Vertex], reach))
        {
          Connect(e, a, b, c.Vertex);
          return true;
        }
      }
      return false;
    };
    // The neighbours first: about two steps in five close a sharp turn, and then the ideal
    // point's projection and the search around it are not needed.
    if (connectFirstValid(candidates))
    {
      return true;
    }
    const double height = std::sqrt(std::max(rho * rho - 0.25 * L * L, 0.0625 * L * L));
    Vec3 ideal, idealN;
    const auto idealAt = Geometry.Project(f.M + f.V * height, Hint[a], ideal, idealN);
    const int idealHint = idealAt.Triangle;
    idealN = Geometry.FrameNormal(idealAt);
    std::vector<Candidate> near;
    Grid.Query(ideal,
      0.7 * rho,
      [&](int v)
      {
        if (v != a && v != b && Dot(N[v], f.Nrm) > 0.3 && Dot(X[v] - f.M, f.V) > 0 &&
          Distance(X[v], ideal) < 0.7 * rho)
        {
          near.push_back({ Distance(X[v], ideal), v });
        }
      });
    std::sort(near.begin(),
      near.end(),
      [](const Candidate& p, const Candidate& q) { return p.Score < q.Score; });
    if (connectFirstValid(near))
    {
      return true;
    }
    if (!Desperate && Valid(f, a, b, -1, ideal, idealN, reach))
    {
      const int v = NewVertex(ideal, idealN, idealHint);
      Connect(e, a, b, v);
      return true;
    }
    return false;
  }

  int SeedChoice;
  size_t TriangleLimit = 0;
  const VirtualGeometry& Geometry;
  const SizingField& Sizing;
  PointGrid Grid;
  std::vector<Vec3> X, N;
  std::vector<int> Hint;
  std::vector<double> Size; ///< the edge length asked at each vertex
  std::vector<std::array<int, 3>> T;
  std::vector<FrontEdge> Edges;
  std::vector<uint32_t> EdgeStamp; ///< the Valid call that last tested each front edge
  uint32_t EdgeCounter = 0;
  std::vector<std::vector<int>> Out, In; ///< a vertex's live front edges, leaving and entering
  /// The ends of the mesh edges leaving a vertex: a handful, faster scanned than hashed.
  std::vector<std::vector<int>> MeshOut;
  /// Each vertex's triangles (w, p, q), as (p, q).
  std::vector<std::vector<std::pair<int, int>>> Around;
  std::vector<char> OnFront;
  std::priority_queue<std::pair<double, int>> Queue; // (-length, edge): shortest first
  TriangleGrid MeshGrid;                             ///< the triangles made so far
  std::vector<uint32_t> MeshStamp;
  uint32_t MeshCounter = 0;
  int AliveEdges = 0;
  int Attempts = 0;       ///< of the edge being advanced
  bool Desperate = false; ///< closing the last holes
};
}

bool AdvancingFrontTriangulation(const VirtualGeometry& geometry,
  const SizingField& sizing,
  int seedChoice,
  std::vector<Vec3>& points,
  std::vector<std::array<int, 3>>& triangles,
  std::vector<int>& locations,
  std::string& why)
{
  Front front(geometry, sizing, seedChoice);
  // The front's decisions (which side is free, what is the same sheet) use normals at the scale
  // of the new triangles.
  return front.Run(points, triangles, locations, why);
}
}

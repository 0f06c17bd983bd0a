#include "vtkRASlicePairTriangulator.h"

#include "RAPlanarGeometry.h"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Constrained_triangulation_plus_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <queue>
#include <tuple>
#include <unordered_map>

namespace
{
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using P2 = vtkRAContourStack::Point2;
using Loops = vtkRASlicePairTriangulator::Loops;

struct VertexInfo
{
  int Index = -1;                          // order of creation, for edge keys
  int A = -1;                              // mesh id as a vertex of the lower contour
  int B = -1;                              // mesh id as a vertex of the upper contour
  int Steiner = -1;                        // index into Result::Steiner
  bool MatchedA = false, MatchedB = false; // §4.2 matching, per slice
};

enum Status : int
{
  Unknown = -1,
  InA = 1,
  InB = 2
};

struct FaceInfo
{
  int Status = Unknown;
  int Region = -1;
  int Lift[3] = { -1, -1, -1 }; // per corner, for vertices on both contours
};

using Vb = CGAL::Triangulation_vertex_base_with_info_2<VertexInfo, K>;
using Fbi = CGAL::Triangulation_face_base_with_info_2<FaceInfo, K>;
using Fb = CGAL::Constrained_triangulation_face_base_2<K, Fbi>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
// Crossings are made vertices beforehand (FindContacts), so no constraint intersection may need
// a constructed point; CGAL throws if one does, instead of silently adding a vertex that the
// neighbouring slice pair would not share.
using Itag = CGAL::No_constraint_intersection_requiring_constructions_tag;
using CDT =
  CGAL::Constrained_triangulation_plus_2<CGAL::Constrained_Delaunay_triangulation_2<K, Tds, Itag>>;
using VH = CDT::Vertex_handle;
using FH = CDT::Face_handle;

/// Which contours an edge of the triangulation belongs to, and their directions (material on the
/// left), as seen from the endpoint with the smaller index.
struct EdgeFlags
{
  bool A = false, AForward = false, B = false, BForward = false;
};

uint64_t Key(VH u, VH w)
{
  const uint64_t a = static_cast<uint32_t>(u->info().Index);
  const uint64_t b = static_cast<uint32_t>(w->info().Index);
  return a < b ? (a << 32 | b) : (b << 32 | a);
}

bool IsS(int status)
{
  return status == InA || status == InB;
}

using ra::planar::Cross;
using ra::planar::Distance2;
using ra::planar::SegmentDistance2;

class PairMesher
{
public:
  PairMesher(double zA,
    double zB,
    double spacing,
    const vtkRASlicePairTriangulator::Matching& matching,
    vtkRASlicePairTriangulator::Result& result)
    : ZA(zA)
    , ZB(zB)
    , Spacing(spacing)
    , Match(matching)
    , Out(result)
  {
  }

  bool Run(const Loops& lower, const Loops& upper, std::string& error)
  {
    try
    {
      this->InsertContours(lower, true);
      this->InsertContours(upper, false);
      this->CollectEdgeFlags();
      this->Classify();
      if (this->Match.Enabled && !lower.empty() && !upper.empty())
      {
        this->MarkMatchedPoints(lower, upper);
        this->StitchMatchedRegions();
        this->Classify();
      }
      this->Out.OtherRegions = static_cast<int>(this->Regions.size()) - this->Out.StitchedRegions;
      this->AddChordalAxisPoints();
      this->Classify();
      this->CollectRegionBoundaries();
      this->ElevateSteinerPoints();
      this->LiftSharedVertices();
      this->Emit();
    }
    catch (const std::exception& e)
    {
      error = std::string("contours of adjacent slices meet in a way that needs a new vertex (") +
        e.what() + ")";
      return false;
    }
    return true;
  }

private:
  struct Segment
  {
    P2 A, B;
  };
  struct Region
  {
    std::vector<Segment> Lower, Upper; // boundary edges acting as A (height zA) and as B (zB)
    double MaxLower = 0.0, MaxUpper = 0.0;
  };

  void InsertContours(const Loops& loops, bool lower)
  {
    for (const auto& loop : loops)
    {
      (lower ? this->LowerVertices : this->UpperVertices).emplace_back(loop.Points.size());
      std::vector<VH>& vh = (lower ? this->LowerVertices : this->UpperVertices).back();
      for (size_t i = 0; i < loop.Points.size(); ++i)
      {
        // Consecutive contour points are neighbours: start each point location at the last one.
        vh[i] = this->Cdt.insert(
          K::Point_2(loop.Points[i][0], loop.Points[i][1]), i > 0 ? vh[i - 1]->face() : FH());
        VertexInfo& info = vh[i]->info();
        if (info.Index < 0)
        {
          info.Index = this->NextIndex++;
        }
        int& id = lower ? info.A : info.B;
        if (id >= 0 && id != loop.Ids[i])
        {
          throw std::runtime_error("two vertices of one slice coincide");
        }
        id = loop.Ids[i];
      }
      for (size_t i = 0; i < vh.size(); ++i)
      {
        const auto cid = this->Cdt.insert_constraint(vh[i], vh[(i + 1) % vh.size()]);
        this->ConstraintIsLower[cid] = lower;
      }
    }
  }

  void CollectEdgeFlags()
  {
    for (auto sc = this->Cdt.subconstraints_begin(); sc != this->Cdt.subconstraints_end(); ++sc)
    {
      const VH u = sc->first.first, w = sc->first.second;
      const bool uLow = u->info().Index < w->info().Index;
      EdgeFlags& flags = this->Flags[Key(u, w)];
      for (auto ctx = this->Cdt.contexts_begin(u, w); ctx != this->Cdt.contexts_end(u, w); ++ctx)
      {
        // The constraint runs from *current to the next vertex: is that from the lower index?
        auto it = ctx->current();
        const VH first = *it;
        const bool forward = (first == u) == uLow;
        if (this->ConstraintIsLower.at(ctx->id()))
        {
          flags.A = true;
          flags.AForward = forward;
        }
        else
        {
          flags.B = true;
          flags.BForward = forward;
        }
      }
    }
  }

  const EdgeFlags* FlagsOf(VH u, VH w) const
  {
    auto it = this->Flags.find(Key(u, w));
    return it == this->Flags.end() ? nullptr : &it->second;
  }

  const EdgeFlags* FlagsOf(FH f, int i) const
  {
    return this->FlagsOf(f->vertex(CDT::ccw(i)), f->vertex(CDT::cw(i)));
  }

  /// Flood fill from outside, toggling A / B membership across their constraints; then regions.
  void Classify()
  {
    for (auto f = this->Cdt.all_faces_begin(); f != this->Cdt.all_faces_end(); ++f)
    {
      f->info().Status = Unknown;
      f->info().Region = -1;
      std::fill(f->info().Lift, f->info().Lift + 3, -1);
    }
    std::queue<FH> queue;
    FH start = this->Cdt.infinite_face();
    start->info().Status = 0;
    queue.push(start);
    while (!queue.empty())
    {
      FH f = queue.front();
      queue.pop();
      for (int i = 0; i < 3; ++i)
      {
        FH g = f->neighbor(i);
        if (g->info().Status != Unknown)
        {
          continue;
        }
        int status = f->info().Status;
        if (const EdgeFlags* e = this->FlagsOf(f, i))
        {
          status ^= (e->A ? InA : 0) | (e->B ? InB : 0);
        }
        g->info().Status = status;
        queue.push(g);
      }
    }
    this->Regions.clear();
    for (auto f = this->Cdt.finite_faces_begin(); f != this->Cdt.finite_faces_end(); ++f)
    {
      if (!IsS(f->info().Status) || f->info().Region >= 0)
      {
        continue;
      }
      const int r = static_cast<int>(this->Regions.size());
      this->Regions.emplace_back();
      std::queue<FH> q;
      f->info().Region = r;
      q.push(f);
      while (!q.empty())
      {
        FH g = q.front();
        q.pop();
        for (int i = 0; i < 3; ++i)
        {
          FH h = g->neighbor(i);
          if (!this->Cdt.is_infinite(h) && h->info().Region < 0 && !this->FlagsOf(g, i) &&
            h->info().Status == g->info().Status)
          {
            h->info().Region = r;
            q.push(h);
          }
        }
      }
    }
  }

  static P2 XY(VH v) { return { v->point().x(), v->point().y() }; }

  /// 0: only on the lower contour, 1: only on the upper, 2: on both, 3: Steiner.
  static int Kind(VH v)
  {
    if (v->info().Steiner >= 0)
    {
      return 3;
    }
    return v->info().A >= 0 ? (v->info().B >= 0 ? 2 : 0) : 1;
  }

  void MarkMatchedPoints(const Loops& lower, const Loops& upper)
  {
    std::vector<std::vector<char>> a, b;
    vtkRASlicePairTriangulator::MatchPoints(lower, upper, this->Match, a, b);
    for (size_t l = 0; l < a.size(); ++l)
      for (size_t k = 0; k < a[l].size(); ++k)
        this->LowerVertices[l][k]->info().MatchedA = a[l][k] != 0;
    for (size_t l = 0; l < b.size(); ++l)
      for (size_t k = 0; k < b[l].size(); ++k)
        this->UpperVertices[l][k]->info().MatchedB = b[l][k] != 0;
  }

  struct HalfEdge
  {
    VH From, To;
    int Level;
  };

  /// Paper §4.3: the advancing rule between chain u and chain v, from (u[i0], v[j0]) to their
  /// ends. Returns false unless every triangle it makes is counter-clockwise (then they tile the
  /// region, whose boundary is simple); \a diagonals receives the u-v edges.
  static bool Advance(const std::vector<VH>& u,
    const std::vector<VH>& v,
    std::vector<std::pair<VH, VH>>& diagonals)
  {
    auto length = [](VH a, VH b)
    { return std::sqrt(CGAL::squared_distance(a->point(), b->point())); };
    size_t i = 0, j = 0;
    const size_t p = u.size() - 1, q = v.size() - 1;
    while (i < p || j < q)
    {
      bool advanceU;
      if (i == p)
        advanceU = false;
      else if (j == q)
        advanceU = true;
      else
        advanceU = length(u[i], u[i + 1]) + length(v[j], u[i + 1]) <
          length(u[i], v[j + 1]) + length(v[j], v[j + 1]);
      const VH a = u[i], b = advanceU ? u[i + 1] : v[j + 1], c = v[j];
      advanceU ? ++i : ++j;
      if (a == b || b == c || a == c)
      {
        continue; // the chains' shared end vertex
      }
      if (CGAL::orientation(a->point(), b->point(), c->point()) != CGAL::LEFT_TURN)
      {
        return false;
      }
      if (u[i] != v[j])
      {
        diagonals.emplace_back(u[i], v[j]);
      }
    }
    return true;
  }

  /// Regions bounded by one matched chain of each slice (between two meeting points) or by one
  /// matched loop of each are stitched with the advancing rule instead of the CDT, by making its
  /// diagonals constraints.
  void StitchMatchedRegions()
  {
    std::vector<std::vector<HalfEdge>> boundary(this->Regions.size());
    for (auto f = this->Cdt.finite_faces_begin(); f != this->Cdt.finite_faces_end(); ++f)
    {
      if (!IsS(f->info().Status))
        continue;
      for (int i = 0; i < 3; ++i)
        if (const EdgeFlags* e = this->FlagsOf(f, i))
          boundary[f->info().Region].push_back(
            { f->vertex(CDT::ccw(i)), f->vertex(CDT::cw(i)), EdgeLevel(*e, f->info().Status) });
    }
    for (size_t r = 0; r < boundary.size(); ++r)
    {
      // Boundary cycles, with the region on their left.
      std::unordered_map<int, size_t> outgoing;
      bool simple = true;
      for (size_t e = 0; e < boundary[r].size() && simple; ++e)
        simple = outgoing.emplace(boundary[r][e].From->info().Index, e).second;
      if (!simple)
        continue;
      std::vector<std::vector<size_t>> cycles;
      std::vector<char> seen(boundary[r].size(), 0);
      for (size_t e0 = 0; e0 < boundary[r].size() && simple; ++e0)
      {
        if (seen[e0])
          continue;
        cycles.emplace_back();
        for (size_t e = e0; !seen[e];)
        {
          seen[e] = 1;
          cycles.back().push_back(e);
          auto it = outgoing.find(boundary[r][e].To->info().Index);
          if (it == outgoing.end())
          {
            simple = false;
            break;
          }
          e = it->second;
        }
      }
      if (!simple || cycles.empty() || cycles.size() > 2)
        continue;
      const auto& B = boundary[r];
      auto matched = [&](VH v, int level)
      { return Kind(v) == 2 || (level == 0 ? v->info().MatchedA : v->info().MatchedB); };
      std::vector<VH> u, v;
      if (cycles.size() == 1)
      {
        // One cycle: an A run and a B run between two meeting points.
        const auto& c = cycles[0];
        const size_t m = c.size();
        size_t start = m, switches = 0;
        for (size_t k = 0; k < m; ++k)
        {
          if (B[c[k]].Level != B[c[(k + m - 1) % m]].Level)
          {
            ++switches;
            if (B[c[k]].Level == 0)
              start = k;
          }
        }
        if (switches != 2 || start == m)
          continue;
        size_t k = start;
        u.push_back(B[c[k]].From);
        for (; B[c[k]].Level == 0; k = (k + 1) % m)
          u.push_back(B[c[k]].To);
        for (; B[c[k]].Level == 1; k = (k + 1) % m)
          v.push_back(B[c[k]].From);
        v.push_back(B[c[start]].From);
        std::reverse(v.begin(), v.end());
      }
      else
      {
        // Two cycles, one per slice: an annulus, tiled loop to loop.
        const auto& c0 = cycles[0];
        const auto& c1 = cycles[1];
        auto uniform = [&](const std::vector<size_t>& c)
        {
          for (size_t e : c)
            if (B[e].Level != B[c[0]].Level)
              return -1;
          return B[c[0]].Level;
        };
        const int l0 = uniform(c0), l1 = uniform(c1);
        if (l0 < 0 || l1 < 0 || l0 == l1)
          continue;
        auto area2 = [&](const std::vector<size_t>& c)
        {
          double a = 0;
          for (size_t e : c)
            a += B[e].From->point().x() * B[e].To->point().y() -
              B[e].To->point().x() * B[e].From->point().y();
          return a;
        };
        const bool firstOuter = area2(c0) > area2(c1);
        const auto& outer = firstOuter ? c0 : c1;
        const auto& inner = firstOuter ? c1 : c0;
        for (size_t e : outer)
          u.push_back(B[e].From);
        u.push_back(u.front());
        std::vector<VH> in;
        for (size_t e : inner)
          in.push_back(B[e].From);
        std::reverse(in.begin(), in.end());
        size_t best = 0;
        for (size_t k = 1; k < in.size(); ++k)
          if (CGAL::squared_distance(in[k]->point(), u[0]->point()) <
            CGAL::squared_distance(in[best]->point(), u[0]->point()))
            best = k;
        for (size_t k = 0; k <= in.size(); ++k)
          v.push_back(in[(best + k) % in.size()]);
      }
      bool allMatched = true;
      for (const auto& e : B)
        allMatched = allMatched && matched(e.From, e.Level) && matched(e.To, e.Level);
      if (!allMatched || u.size() + v.size() < 4)
        continue;
      std::vector<std::pair<VH, VH>> diagonals;
      if (cycles.size() == 2)
        diagonals.emplace_back(u.front(), v.front());
      if (!Advance(u, v, diagonals))
        continue;
      // A diagonal ending at a vertex shared by both slices may be lifted flat into a slice
      // plane that the neighbouring pair also uses: leave such regions to the CDT.
      bool flatFree = true;
      for (const auto& d : diagonals)
        flatFree = flatFree &&
          (this->FlagsOf(d.first, d.second) || (Kind(d.first) != 2 && Kind(d.second) != 2));
      if (!flatFree)
        continue;
      for (const auto& d : diagonals)
        if (!this->FlagsOf(d.first, d.second))
          this->Cdt.insert_constraint(d.first, d.second);
      ++this->Out.StitchedRegions;
    }
  }

  /// Paper §4.4: Steiner points on the chordal axis of the remaining regions.
  void AddChordalAxisPoints()
  {
    std::vector<std::pair<P2, int>> points; // and the slice a chord joins two vertices of, or -1
    const double longChord = 3.0 * this->Spacing;
    for (auto f = this->Cdt.finite_faces_begin(); f != this->Cdt.finite_faces_end(); ++f)
    {
      if (!IsS(f->info().Status))
      {
        continue;
      }
      int chords = 0;
      for (int i = 0; i < 3; ++i)
      {
        FH g = f->neighbor(i);
        if (this->FlagsOf(f, i) || this->Cdt.is_infinite(g) || g->info().Region != f->info().Region)
        {
          continue;
        }
        ++chords;
        if (&*g < &*f)
        {
          continue; // each chord once
        }
        if (this->Cdt.is_constrained(CDT::Edge(f, i)))
        {
          continue; // a diagonal of the advancing rule: a point beside it would leave a sliver
        }
        const VH p = f->vertex(CDT::ccw(i)), q = f->vertex(CDT::cw(i));
        const int kp = Kind(p), kq = Kind(q);
        const bool acrossSlices = (kp == 0 && kq == 1) || (kp == 1 && kq == 0);
        const P2 a = XY(p), b = XY(q);
        if (!acrossSlices || std::hypot(a[0] - b[0], a[1] - b[1]) > longChord)
        {
          const int strip = kp == kq && kp < 2 ? kp : -1;
          points.push_back({ { 0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1]) }, strip });
        }
      }
      if (chords == 3)
      {
        // A junction triangle: the chordal axis branches at its centre.
        const P2 a = XY(f->vertex(0)), b = XY(f->vertex(1)), c = XY(f->vertex(2));
        points.push_back({ { (a[0] + b[0] + c[0]) / 3.0, (a[1] + b[1] + c[1]) / 3.0 }, -1 });
      }
    }
    for (const auto& [p, strip] : points)
    {
      VH v = this->Cdt.insert(K::Point_2(p[0], p[1]));
      if (v->info().Index >= 0)
      {
        continue; // fell on an existing vertex
      }
      v->info().Index = this->NextIndex++;
      v->info().Steiner = static_cast<int>(this->Out.Steiner.size());
      this->Out.Steiner.push_back({ p[0], p[1], 0.0 });
      this->SteinerStrip.resize(this->Out.Steiner.size(), -1);
      this->SteinerStrip.back() = strip;
    }
  }

  /// The level (0: lower contour, 1: upper) at which a constrained edge bounds faces of \a status.
  static int EdgeLevel(const EdgeFlags& e, int status)
  {
    if (e.A && !e.B)
    {
      return 0;
    }
    if (e.B && !e.A)
    {
      return 1;
    }
    // On both contours with opposite directions: it is the lower contour's edge for the side
    // inside the lower slice, the upper contour's for the other.
    return status == InA ? 0 : 1;
  }

  void CollectRegionBoundaries()
  {
    for (auto f = this->Cdt.finite_faces_begin(); f != this->Cdt.finite_faces_end(); ++f)
    {
      if (!IsS(f->info().Status))
      {
        continue;
      }
      for (int i = 0; i < 3; ++i)
      {
        if (const EdgeFlags* e = this->FlagsOf(f, i))
        {
          Region& r = this->Regions[f->info().Region];
          const Segment s{ XY(f->vertex(CDT::ccw(i))), XY(f->vertex(CDT::cw(i))) };
          (EdgeLevel(*e, f->info().Status) == 0 ? r.Lower : r.Upper).push_back(s);
        }
      }
    }
  }

  static double NearestDistance(const P2& p, const std::vector<Segment>& segments)
  {
    double d2 = 1e300;
    for (const Segment& s : segments)
    {
      d2 = std::min(d2, SegmentDistance2(p, s.A, s.B));
    }
    return std::sqrt(d2);
  }

  /// How far a dome half the slice gap high rises at distance \a d from its rim, elliptic up to
  /// \a reach from it and level beyond (signed: toward the upper slice).
  double DomeRise(double d, double reach) const
  {
    const double t = reach > 0 ? std::min(1.0, d / reach) : 1.0;
    return 0.5 * (this->ZB - this->ZA) * std::sqrt(t * (2.0 - t));
  }

  /// The height of a point of \a region. \a strip: the slice (0 lower, 1 upper) whose two
  /// boundary vertices the chord the point halves joins, or -1.
  double Height(const P2& p, int region, bool updateMax, int strip = -1)
  {
    Region& r = this->Regions[region];
    const double gap = this->ZB - this->ZA;
    if (!r.Lower.empty() && !r.Upper.empty())
    {
      const double dA = NearestDistance(p, r.Lower), dB = NearestDistance(p, r.Upper);
      double z = this->ZA + gap * (dA + dB > 0 ? dA / (dA + dB) : 0.5);
      // A narrow strip of one slice's region far from the other slice's boundary (an arm a few
      // mm wide, far from it) would be interpolated to within 0.1 mm of its
      // slice, and with the next slice pair's strip make a wafer 0.2 mm thick that no remesh can
      // follow. It rises at least as a cap's rim does, but no higher than it is wide (its
      // half-width, the distance from its edge to the chord's midpoint): a narrower strip would
      // stand as a blade.
      const double rim = strip == 0 ? dA : dB;
      const double rimRise = this->DomeRise(rim, 0.5 * std::abs(gap)); // round at its rim
      const double rise = std::copysign(std::min(std::abs(rimRise), rim), gap);
      if (strip == 0 && std::abs(rise) > std::abs(z - this->ZA))
      {
        z = this->ZA + rise;
      }
      else if (strip == 1 && std::abs(rise) > std::abs(this->ZB - z))
      {
        z = this->ZB - rise;
      }
      return z;
    }
    // One slice only: a dome half the gap high, elliptic in the normalised distance.
    const bool lower = !r.Lower.empty();
    const double d = NearestDistance(p, lower ? r.Lower : r.Upper);
    double& dmax = lower ? r.MaxLower : r.MaxUpper;
    if (updateMax)
    {
      dmax = std::max(dmax, d);
      return 0.0;
    }
    const double rise = this->DomeRise(d, dmax);
    return lower ? this->ZA + rise : this->ZB - rise;
  }

  int RegionOf(VH v) const
  {
    auto fc = this->Cdt.incident_faces(v), done = fc;
    do
    {
      if (!this->Cdt.is_infinite(fc) && IsS(fc->info().Status))
      {
        return fc->info().Region;
      }
    } while (++fc != done);
    return -1;
  }

  void ElevateSteinerPoints()
  {
    std::vector<std::pair<VH, int>> steiner;
    for (auto v = this->Cdt.finite_vertices_begin(); v != this->Cdt.finite_vertices_end(); ++v)
    {
      if (v->info().Steiner >= 0)
      {
        steiner.emplace_back(v, this->RegionOf(v));
      }
    }
    for (auto& s : steiner)
    {
      if (s.second >= 0)
      {
        this->Height(XY(s.first), s.second, true);
      }
    }
    for (auto& s : steiner)
    {
      const int index = s.first->info().Steiner;
      auto& out = this->Out.Steiner[index];
      const int strip =
        index < static_cast<int>(this->SteinerStrip.size()) ? this->SteinerStrip[index] : -1;
      out[2] = s.second >= 0 ? this->Height(XY(s.first), s.second, false, strip)
                             : 0.5 * (this->ZA + this->ZB);
    }
  }

  /// A vertex on both contours is two mesh vertices; around it, each sector of region faces
  /// between two constrained edges takes the lower or the upper one, switching once where its
  /// bounding edges belong to different slices.
  void LiftSharedVertices()
  {
    for (auto v = this->Cdt.finite_vertices_begin(); v != this->Cdt.finite_vertices_end(); ++v)
    {
      if (Kind(v) != 2)
      {
        continue;
      }
      std::vector<FH> faces;
      auto fc = this->Cdt.incident_faces(v), done = fc;
      do
      {
        faces.push_back(fc);
      } while (++fc != done);
      const size_t m = faces.size();
      // Edge k lies between faces[k] and faces[k+1].
      std::vector<const EdgeFlags*> edge(m);
      std::vector<size_t> constrained;
      for (size_t k = 0; k < m; ++k)
      {
        FH f = faces[k];
        const int i = f->index(v);
        edge[k] = this->FlagsOf(v, f->vertex(CDT::cw(i)));
        if (edge[k])
        {
          constrained.push_back(k);
        }
      }
      for (size_t j = 0; j < constrained.size(); ++j)
      {
        const size_t c0 = constrained[j];
        const size_t c1 = constrained[(j + 1) % constrained.size()];
        const size_t count = (c1 + m - c0) % m == 0 ? m : (c1 + m - c0) % m;
        FH first = faces[(c0 + 1) % m];
        if (this->Cdt.is_infinite(first) || !IsS(first->info().Status))
        {
          continue;
        }
        const int status = first->info().Status;
        const int ls = EdgeLevel(*edge[c0], status), le = EdgeLevel(*edge[c1], status);
        for (size_t t = 0; t < count; ++t)
        {
          FH f = faces[(c0 + 1 + t) % m];
          const int level = ls == le ? ls : (count >= 2 ? (t < count / 2 ? ls : le) : ls);
          f->info().Lift[f->index(v)] = level == 0 ? v->info().A : v->info().B;
        }
      }
    }
  }

  int Lift(FH f, int i) const
  {
    const VH v = f->vertex(i);
    switch (Kind(v))
    {
      case 0:
        return v->info().A;
      case 1:
        return v->info().B;
      case 3:
        return -(v->info().Steiner + 1);
      default:
        return f->info().Lift[i] >= 0 ? f->info().Lift[i] : v->info().A;
    }
  }

  /// Height level of a lifted id at a face corner: 0 lower, 1 upper, 2 Steiner.
  static int LevelOf(VH v, int id)
  {
    if (id < 0)
    {
      return 2;
    }
    return id == v->info().A ? 0 : 1;
  }

  void AddTriangle(int a, int b, int c)
  {
    if (a != b && b != c && a != c)
    {
      this->Out.Triangles.push_back({ a, b, c });
    }
  }

  /// The polygon [y0, x0, x1, y1] without repeated corners, as triangles.
  void AddWall(int y0, int x0, int x1, int y1)
  {
    if (x0 == x1 && y0 == y1)
    {
      return;
    }
    if (x0 == x1)
    {
      this->AddTriangle(y0, x0, y1);
    }
    else if (y0 == y1)
    {
      this->AddTriangle(y0, x0, x1);
    }
    else
    {
      this->AddTriangle(y0, x0, x1);
      this->AddTriangle(y0, x1, y1);
    }
  }

  void Emit()
  {
    for (auto f = this->Cdt.finite_faces_begin(); f != this->Cdt.finite_faces_end(); ++f)
    {
      const int status = f->info().Status;
      if (!IsS(status))
      {
        continue;
      }
      // Material below (inside the lower slice only): the normal points up, counter-clockwise.
      const bool ccw = status == InA;
      int id[3], level[3];
      for (int i = 0; i < 3; ++i)
      {
        id[i] = this->Lift(f, i);
        level[i] = LevelOf(f->vertex(i), id[i]);
      }
      const int order[3] = { 0, ccw ? 1 : 2, ccw ? 2 : 1 };
      if (level[0] != 2 && level[0] == level[1] && level[1] == level[2])
      {
        // Flat: all three corners on one slice. Lift its centre so it cannot lie in the plane of
        // a triangle of the neighbouring slice pair.
        P2 c{ 0, 0 };
        for (int i = 0; i < 3; ++i)
        {
          c[0] += f->vertex(i)->point().x() / 3.0;
          c[1] += f->vertex(i)->point().y() / 3.0;
        }
        const int s = -(static_cast<int>(this->Out.Steiner.size()) + 1);
        this->Out.Steiner.push_back({ c[0], c[1], this->Height(c, f->info().Region, false) });
        for (int e = 0; e < 3; ++e)
        {
          this->AddTriangle(id[order[e]], id[order[(e + 1) % 3]], s);
        }
      }
      else
      {
        this->AddTriangle(id[order[0]], id[order[1]], id[order[2]]);
      }
      // Walls where this face's lift of an edge differs from its neighbour's or its contour's.
      for (int i = 0; i < 3; ++i)
      {
        const int ip = CDT::ccw(i), iq = CDT::cw(i); // edge ip -> iq is counter-clockwise
        const int ix = ccw ? ip : iq, iy = ccw ? iq : ip;
        const VH vx = f->vertex(ix), vy = f->vertex(iy);
        const int xf = id[ix], yf = id[iy];
        int xg, yg;
        if (const EdgeFlags* e = this->FlagsOf(f, i))
        {
          const int lv = EdgeLevel(*e, status);
          xg = lv == 0 ? vx->info().A : vx->info().B;
          yg = lv == 0 ? vy->info().A : vy->info().B;
        }
        else
        {
          FH g = f->neighbor(i);
          if (this->Cdt.is_infinite(g) || !IsS(g->info().Status) || &*g < &*f)
          {
            continue; // the neighbour emits this pair's wall, once
          }
          xg = this->Lift(g, g->index(vx));
          yg = this->Lift(g, g->index(vy));
        }
        this->AddWall(yf, xf, xg, yg);
      }
    }
    // Edges on both contours with the same direction: a vertical quad, the solid's straight side.
    for (const auto& kv : this->Flags)
    {
      const EdgeFlags& e = kv.second;
      if (!(e.A && e.B && e.AForward == e.BForward))
      {
        continue;
      }
      VH u = this->ByIndex(static_cast<int>(kv.first >> 32));
      VH w = this->ByIndex(static_cast<int>(kv.first & 0xffffffffu));
      if (!e.AForward)
      {
        std::swap(u, w);
      }
      this->AddWall(u->info().B, u->info().A, w->info().A, w->info().B);
    }
  }

  VH ByIndex(int index)
  {
    if (this->IndexToVertex.empty())
    {
      for (auto v = this->Cdt.finite_vertices_begin(); v != this->Cdt.finite_vertices_end(); ++v)
      {
        this->IndexToVertex[v->info().Index] = v;
      }
    }
    return this->IndexToVertex.at(index);
  }

  CDT Cdt;
  double ZA, ZB, Spacing;
  vtkRASlicePairTriangulator::Matching Match;
  std::vector<std::vector<VH>> LowerVertices, UpperVertices;
  vtkRASlicePairTriangulator::Result& Out;
  int NextIndex = 0;
  std::map<CDT::Constraint_id, bool> ConstraintIsLower;
  std::unordered_map<uint64_t, EdgeFlags> Flags;
  std::vector<Region> Regions;
  std::vector<int> SteinerStrip; ///< per Steiner point: the slice its chord joins, or -1
  std::unordered_map<int, VH> IndexToVertex;
};
} // namespace

bool vtkRASlicePairTriangulator::Triangulate(const Loops& lower,
  double lowerHeight,
  const Loops& upper,
  double upperHeight,
  double spacing,
  const Matching& matching,
  Result& result,
  std::string& error)
{
  result = Result();
  PairMesher mesher(lowerHeight, upperHeight, spacing, matching, result);
  return mesher.Run(lower, upper, error);
}

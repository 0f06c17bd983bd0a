// vtkRASlicePairTriangulator's contact search and point matching (paper §4.1): where the
// contours of two neighbouring slices touch or cross once projected, and which of their points
// pair up.
#include "vtkRASlicePairTriangulator.h"

#include "RAPlanarGeometry.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <unordered_map>
#include <vector>

namespace
{
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using ra::planar::Cross;
using ra::planar::Distance2;
using ra::planar::SegmentDistance2;
using P2 = vtkRAContourStack::Point2;
using Loops = vtkRASlicePairTriangulator::Loops;
}

namespace
{
/// Uniform grid over segments of a set of loops, for near-linear contact queries. Its entries
/// (column, segment) are one table, row by row, each row sorted (a cell's segments in segment
/// order): the grid is built for both slices of every pair, many times while the contacts
/// settle, and cells of twice the mean segment would make a dense table mostly empty.
class SegmentGrid
{
public:
  struct Seg
  {
    size_t Loop, Edge;
  };

  SegmentGrid(const Loops& loops, double margin)
    : Margin(margin)
  {
    double total = 0;
    for (size_t l = 0; l < loops.size(); ++l)
    {
      const auto& p = loops[l].Points;
      for (size_t i = 0; i < p.size(); ++i)
      {
        this->Segs.push_back({ l, i });
        const P2& a = p[i];
        const P2& b = p[(i + 1) % p.size()];
        total += std::sqrt(Distance2(a, b));
        for (int k = 0; k < 2; ++k)
        {
          this->Lo[k] = std::min(this->Lo[k], std::min(a[k], b[k]));
          this->Hi[k] = std::max(this->Hi[k], std::max(a[k], b[k]));
        }
      }
    }
    if (this->Segs.empty())
    {
      return;
    }
    this->Cell = std::max(1e-9, 2.0 * total / this->Segs.size());
    this->Nx = static_cast<long>((this->Hi[0] - this->Lo[0]) / this->Cell) + 1;
    this->Ny = static_cast<long>((this->Hi[1] - this->Lo[1]) / this->Cell) + 1;
    // Counting sort by row, then each (short) row by column and segment.
    std::vector<long> ranges(4 * this->Segs.size());
    this->RowStart.assign(static_cast<size_t>(this->Ny) + 1, 0);
    for (size_t j = 0; j < this->Segs.size(); ++j)
    {
      const auto& p = loops[this->Segs[j].Loop].Points;
      long* r = &ranges[4 * j];
      this->Range(p[this->Segs[j].Edge], p[(this->Segs[j].Edge + 1) % p.size()], r);
      for (long y = r[2]; y <= r[3]; ++y)
      {
        this->RowStart[y + 1] += r[1] - r[0] + 1;
      }
    }
    for (size_t y = 1; y < this->RowStart.size(); ++y)
    {
      this->RowStart[y] += this->RowStart[y - 1];
    }
    this->Entries.resize(this->RowStart.back());
    std::vector<size_t> fill(this->RowStart.begin(), this->RowStart.end() - 1);
    for (size_t j = 0; j < this->Segs.size(); ++j)
    {
      const long* r = &ranges[4 * j];
      for (long y = r[2]; y <= r[3]; ++y)
        for (long x = r[0]; x <= r[1]; ++x)
          this->Entries[fill[y]++] = { x, j };
    }
    for (long y = 0; y < this->Ny; ++y)
    {
      std::sort(this->Entries.begin() + static_cast<std::ptrdiff_t>(this->RowStart[y]),
        this->Entries.begin() + static_cast<std::ptrdiff_t>(this->RowStart[y + 1]));
    }
  }

  /// Calls \a visit with each segment whose cells the box of (a, b), grown by the margin,
  /// touches. A segment spanning several cells may come twice; its insertions are then identical
  /// and ApplyInsertions drops the copy, which is cheaper than sorting every answer.
  template<typename Visit>
  void ForEach(const P2& a, const P2& b, Visit&& visit) const
  {
    if (this->Segs.empty())
    {
      return;
    }
    long r[4];
    this->Range(a, b, r);
    for (long y = r[2]; y <= r[3]; ++y)
    {
      const auto begin = this->Entries.begin() + static_cast<std::ptrdiff_t>(this->RowStart[y]);
      const auto end = this->Entries.begin() + static_cast<std::ptrdiff_t>(this->RowStart[y + 1]);
      for (auto it = std::lower_bound(begin, end, std::make_pair(r[0], size_t(0)));
           it != end && it->first <= r[1];
           ++it)
      {
        visit(it->second);
      }
    }
  }

  std::vector<Seg> Segs;

private:
  void Range(const P2& a, const P2& b, long r[4]) const
  {
    auto clampX = [&](double v) {
      return std::min(
        this->Nx - 1, std::max(0L, static_cast<long>((v - this->Lo[0]) / this->Cell)));
    };
    auto clampY = [&](double v) {
      return std::min(
        this->Ny - 1, std::max(0L, static_cast<long>((v - this->Lo[1]) / this->Cell)));
    };
    r[0] = clampX(std::min(a[0], b[0]) - this->Margin);
    r[1] = clampX(std::max(a[0], b[0]) + this->Margin);
    r[2] = clampY(std::min(a[1], b[1]) - this->Margin);
    r[3] = clampY(std::max(a[1], b[1]) + this->Margin);
  }

  double Margin;
  double Lo[2] = { 1e300, 1e300 }, Hi[2] = { -1e300, -1e300 };
  double Cell = 1.0;
  long Nx = 1, Ny = 1;
  std::vector<size_t> RowStart;                 // row y's entries: [RowStart[y], RowStart[y + 1])
  std::vector<std::pair<long, size_t>> Entries; // (column, segment), sorted within each row
};

/// Orientation of (a, b, c) on the lattice of pitch \a quantum that the contours' vertices lie on
/// (vtkRAContourStack::Quantize): exact in integers, where the floating-point filter of CGAL's
/// predicate fails on every collinear triple (contours on one pixel grid share lines across
/// slices, so such triples are common) and falls back to multiprecision. CGAL's answer for a
/// point off the lattice.
CGAL::Orientation LatticeOrientation(const P2& a, const P2& b, const P2& c, double quantum)
{
  // A floating-point determinant far enough from zero has the right sign (the bound of a
  // static filter: a few roundings of the two products).
  const double l = (b[0] - a[0]) * (c[1] - a[1]), r = (b[1] - a[1]) * (c[0] - a[0]);
  const double det = l - r,
               bound = 8 * std::numeric_limits<double>::epsilon() * (std::abs(l) + std::abs(r));
  if (det > bound)
  {
    return CGAL::LEFT_TURN;
  }
  if (det < -bound)
  {
    return CGAL::RIGHT_TURN;
  }
  long long k[6];
  const double v[6] = { a[0], a[1], b[0], b[1], c[0], c[1] };
  for (int i = 0; i < 6; ++i)
  {
    const double x = v[i] / quantum;
    k[i] = std::abs(x) <= 4e18 ? std::llround(x) : 0;
    if (!(std::abs(x) <= 4e18) || std::abs(x - static_cast<double>(k[i])) > 1e-3)
    {
      return CGAL::orientation(
        K::Point_2(a[0], a[1]), K::Point_2(b[0], b[1]), K::Point_2(c[0], c[1]));
    }
  }
  const __int128 cross = static_cast<__int128>(k[2] - k[0]) * (k[5] - k[1]) -
    static_cast<__int128>(k[3] - k[1]) * (k[4] - k[0]);
  return cross > 0 ? CGAL::LEFT_TURN : (cross < 0 ? CGAL::RIGHT_TURN : CGAL::COLLINEAR);
}

double Param(const P2& a, const P2& b, const P2& p)
{
  const double dx = b[0] - a[0], dy = b[1] - a[1];
  return ((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / (dx * dx + dy * dy);
}

/// A vertex of the other slice that lies within half a pitch of both edges at a sharp corner is
/// inserted into both, so the loop runs x, corner, x: out to the corner and straight back. That
/// spike has no width, and the corner (a pitch from x) is x to the lattice: the loop keeps x once.
void CutZeroWidthSpikes(std::vector<P2>& points)
{
  bool cut = true;
  while (cut && points.size() > 3)
  {
    cut = false;
    const size_t n = points.size();
    for (size_t i = 0; i < n; ++i)
    {
      if (points[(i + n - 1) % n] == points[(i + 1) % n])
      {
        // Drop the corner and the second visit of x (the later index first).
        const size_t corner = i, second = (i + 1) % n;
        points.erase(points.begin() + static_cast<std::ptrdiff_t>(std::max(corner, second)));
        points.erase(points.begin() + static_cast<std::ptrdiff_t>(std::min(corner, second)));
        cut = true;
        break;
      }
    }
  }
}
} // namespace

void vtkRASlicePairTriangulator::FindContacts(const Loops& lower,
  const Loops& upper,
  double tolerance,
  std::vector<Insertion>& intoLower,
  std::vector<Insertion>& intoUpper)
{
  const SegmentGrid gridUpper(upper, tolerance), gridLower(lower, tolerance);
  // Distinct vertices are lattice points, at least one pitch apart: half a pitch from an edge
  // means on it.
  const double tol2 = 0.25 * tolerance * tolerance;
  auto ends = [](const Loops& loops, const SegmentGrid::Seg& s, P2& a, P2& b)
  {
    const auto& p = loops[s.Loop].Points;
    a = p[s.Edge];
    b = p[(s.Edge + 1) % p.size()];
  };
  // 1. A vertex of one slice within the tolerance of the other's edge (away from its ends)
  //    becomes a vertex of that edge too.
  auto vertexOnEdges =
    [&](const Loops& from, const Loops& onto, const SegmentGrid& grid, std::vector<Insertion>& into)
  {
    for (const auto& l : from)
      for (const P2& v : l.Points)
      {
        grid.ForEach(v,
          v,
          [&](size_t j)
          {
            P2 a, b;
            ends(onto, grid.Segs[j], a, b);
            if (std::min(a[0], b[0]) - v[0] > tolerance ||
              v[0] - std::max(a[0], b[0]) > tolerance || std::min(a[1], b[1]) - v[1] > tolerance ||
              v[1] - std::max(a[1], b[1]) > tolerance)
            {
              return; // outside the edge's box
            }
            if (v == a || v == b || SegmentDistance2(v, a, b) >= tol2)
            {
              return;
            }
            const double t = Param(a, b, v);
            if (t > 0 && t < 1)
            {
              into.push_back({ grid.Segs[j].Loop, grid.Segs[j].Edge, t, v });
            }
          });
      }
  };
  vertexOnEdges(upper, lower, gridLower, intoLower);
  vertexOnEdges(lower, upper, gridUpper, intoUpper);
  if (!intoLower.empty() || !intoUpper.empty())
  {
    return; // crossings are looked for once the touching vertices are shared
  }
  // 2. Proper crossings, far from every endpoint: one new point, the same in both contours.
  for (const auto& s : gridLower.Segs)
  {
    P2 a0, a1;
    ends(lower, s, a0, a1);
    gridUpper.ForEach(a0,
      a1,
      [&](size_t j)
      {
        P2 b0, b1;
        ends(upper, gridUpper.Segs[j], b0, b1);
        if (std::max(a0[0], a1[0]) < std::min(b0[0], b1[0]) ||
          std::max(b0[0], b1[0]) < std::min(a0[0], a1[0]) ||
          std::max(a0[1], a1[1]) < std::min(b0[1], b1[1]) ||
          std::max(b0[1], b1[1]) < std::min(a0[1], a1[1]))
        {
          return; // disjoint boxes: no need for the orientation tests
        }
        if (a0 == b0 || a0 == b1 || a1 == b0 || a1 == b1)
        {
          return; // a shared end: no proper crossing
        }
        const auto o1 = LatticeOrientation(a0, a1, b0, tolerance);
        const auto o2 = LatticeOrientation(a0, a1, b1, tolerance);
        const auto o3 = LatticeOrientation(b0, b1, a0, tolerance);
        const auto o4 = LatticeOrientation(b0, b1, a1, tolerance);
        if (!(o1 * o2 < 0 && o3 * o4 < 0))
        {
          return;
        }
        const double d =
          Cross({ 0, 0 }, { a1[0] - a0[0], a1[1] - a0[1] }, { b1[0] - b0[0], b1[1] - b0[1] });
        const double t =
          Cross({ 0, 0 }, { b0[0] - a0[0], b0[1] - a0[1] }, { b1[0] - b0[0], b1[1] - b0[1] }) / d;
        const P2 x = vtkRAContourStack::Quantize(
          { a0[0] + t * (a1[0] - a0[0]), a0[1] + t * (a1[1] - a0[1]) }, tolerance);
        if (x == a0 || x == a1)
        {
          // The crossing is (to the lattice) a vertex of the lower edge: the upper edge passes
          // through that vertex instead.
          intoUpper.push_back(
            { gridUpper.Segs[j].Loop, gridUpper.Segs[j].Edge, Param(b0, b1, x), x });
          return;
        }
        if (x == b0 || x == b1)
        {
          intoLower.push_back({ s.Loop, s.Edge, t, x });
          return;
        }
        intoLower.push_back({ s.Loop, s.Edge, t, x });
        intoUpper.push_back(
          { gridUpper.Segs[j].Loop, gridUpper.Segs[j].Edge, Param(b0, b1, x), x });
      });
  }
}

void vtkRASlicePairTriangulator::ApplyInsertions(Loops& loops, std::vector<Insertion> insertions)
{
  std::sort(insertions.begin(),
    insertions.end(),
    [](const Insertion& a, const Insertion& b) {
      return a.Loop != b.Loop ? a.Loop < b.Loop : (a.Edge != b.Edge ? a.Edge < b.Edge : a.T < b.T);
    });
  size_t k = 0;
  for (size_t l = 0; l < loops.size(); ++l)
  {
    if (k >= insertions.size() || insertions[k].Loop != l)
    {
      continue;
    }
    const auto& old = loops[l].Points;
    std::vector<P2> points;
    points.reserve(old.size() + 8);
    for (size_t e = 0; e < old.size(); ++e)
    {
      points.push_back(old[e]);
      for (; k < insertions.size() && insertions[k].Loop == l && insertions[k].Edge == e; ++k)
      {
        const P2& x = insertions[k].Point;
        if (x != points.back() && x != old[(e + 1) % old.size()])
        {
          points.push_back(x);
        }
      }
    }
    CutZeroWidthSpikes(points);
    loops[l].Points = std::move(points);
    loops[l].Ids.clear();
  }
}

void vtkRASlicePairTriangulator::MatchPoints(const Loops& lower,
  const Loops& upper,
  const Matching& m,
  std::vector<std::vector<char>>& lowerMatched,
  std::vector<std::vector<char>>& upperMatched)
{
  struct Votes
  {
    int Count = 0;
    double Score = 0.0;
  };
  // Edge direction at a point: along its two neighbours, so both slices compare like with like.
  auto tangents = [](const Loops& loops)
  {
    std::vector<std::vector<P2>> t(loops.size());
    for (size_t l = 0; l < loops.size(); ++l)
    {
      const auto& p = loops[l].Points;
      for (size_t k = 0; k < p.size(); ++k)
      {
        const P2& a = p[(k + p.size() - 1) % p.size()];
        const P2& b = p[(k + 1) % p.size()];
        const double dx = b[0] - a[0], dy = b[1] - a[1], n = std::sqrt(dx * dx + dy * dy);
        t[l].push_back(n > 0 ? P2{ dx / n, dy / n } : P2{ 0, 0 });
      }
    }
    return t;
  };
  const auto ta = tangents(lower), tb = tangents(upper);
  std::vector<std::vector<Votes>> va(lower.size()), vb(upper.size());
  for (size_t l = 0; l < lower.size(); ++l)
    va[l].resize(lower[l].Points.size());
  for (size_t l = 0; l < upper.size(); ++l)
    vb[l].resize(upper[l].Points.size());
  // Spatial index over the upper points, cells of T_dist: each query reads 3 x 3 cells.
  const double cell = std::max(1e-9, m.DistanceThreshold);
  auto key = [cell](const P2& p)
  {
    // The shift on unsigned bits: shifting a negative signed value is undefined.
    return static_cast<long long>(
      (static_cast<unsigned long long>(static_cast<long long>(std::floor(p[0] / cell))) << 32) ^
      static_cast<unsigned long long>(
        static_cast<long long>(std::floor(p[1] / cell) + 2147483648.0)));
  };
  std::unordered_map<long long, std::vector<std::pair<size_t, size_t>>> grid;
  for (size_t l = 0; l < upper.size(); ++l)
    for (size_t k = 0; k < upper[l].Points.size(); ++k)
      grid[key(upper[l].Points[k])].emplace_back(l, k);
  const double cosLimit = std::cos(m.AngleThreshold * M_PI / 180.0);
  const double d2max = m.DistanceThreshold * m.DistanceThreshold;
  for (size_t l = 0; l < lower.size(); ++l)
    for (size_t k = 0; k < lower[l].Points.size(); ++k)
    {
      const P2& p = lower[l].Points[k];
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx)
        {
          auto it = grid.find(key({ p[0] + dx * cell, p[1] + dy * cell }));
          if (it == grid.end())
            continue;
          for (const auto& q : it->second)
          {
            const double d2 = Distance2(p, upper[q.first].Points[q.second]);
            const P2& t1 = ta[l][k];
            const P2& t2 = tb[q.first][q.second];
            if (d2 > d2max || t1[0] * t2[0] + t1[1] * t2[1] < cosLimit)
              continue;
            const double score = 1.0 / (std::sqrt(d2) + 0.01);
            va[l][k].Count++;
            va[l][k].Score += score;
            vb[q.first][q.second].Count++;
            vb[q.first][q.second].Score += score;
          }
        }
    }
  auto decide = [&m](const std::vector<std::vector<Votes>>& v, std::vector<std::vector<char>>& out)
  {
    out.assign(v.size(), {});
    for (size_t l = 0; l < v.size(); ++l)
      for (const Votes& x : v[l])
        out[l].push_back(x.Count >= m.MinimumVotes && x.Score > m.MinimumScore);
  };
  decide(va, lowerMatched);
  decide(vb, upperMatched);
}

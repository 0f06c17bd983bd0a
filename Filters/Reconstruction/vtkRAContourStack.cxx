#include "vtkRAContourStack.h"

#include "RAContourRepair.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkRAContourSchema.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_2_algorithms.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <unordered_map>

namespace
{
/// Where repaired loops touch, they are pulled apart by this fraction of the point spacing: far
/// above the vertex lattice (1e-5 of it), far below anything a reader of the model could see.
constexpr double TouchGap = 0.01;

/// A grid of pitch h samples a curve at h / cos(theta) for a direction theta within 45° of the
/// lines' normal, on average 4 asinh(1) / pi h: the pitch that gives mean vertex gaps of Spacing.
const double GridPitch = M_PI / (4.0 * std::asinh(1.0));

/// Slices are thin when their gap is below the point spacing by more than rounding: isotropic
/// voxels, whose gap equals their pixel size, are not.
constexpr double ThinSliceRounding = 1e-3;

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using P2 = vtkRAContourStack::Point2;
using Loop = vtkRAContourStack::Loop;

K::Point_2 ToCGAL(const P2& p)
{
  return K::Point_2(p[0], p[1]);
}

double Distance(const P2& a, const P2& b)
{
  return std::hypot(a[0] - b[0], a[1] - b[1]);
}

void Normalize(double v[3])
{
  const double n = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  for (int i = 0; i < 3; ++i)
  {
    v[i] /= n;
  }
}

double Perimeter(const std::vector<P2>& p)
{
  double len = 0.0;
  for (size_t i = 0; i < p.size(); ++i)
  {
    len += Distance(p[i], p[(i + 1) % p.size()]);
  }
  return len;
}

/// Removes consecutive duplicates (including the closing repeat).
void RemoveDuplicates(std::vector<P2>& p, double tolerance)
{
  std::vector<P2> out;
  for (const P2& q : p)
  {
    if (out.empty() || Distance(out.back(), q) > tolerance)
    {
      out.push_back(q);
    }
  }
  while (out.size() > 1 && Distance(out.front(), out.back()) <= tolerance)
  {
    out.pop_back();
  }
  p.swap(out);
}

/// Keyholes: planning systems join a hole to its outer contour by a zero-width channel, walked
/// once in each direction. Each pair of exactly reversed edges splits the loop in two, repeatedly.
void SplitKeyholes(std::vector<std::vector<P2>>& loops)
{
  for (size_t l = 0; l < loops.size(); ++l)
  {
    bool split = true;
    while (split)
    {
      split = false;
      std::vector<P2>& p = loops[l];
      const size_t n = p.size();
      std::map<std::pair<P2, P2>, size_t> edges;
      for (size_t i = 0; i < n && !split; ++i)
      {
        const P2& a = p[i];
        const P2& b = p[(i + 1) % n];
        auto it = edges.find({ b, a });
        if (it == edges.end())
        {
          edges[{ a, b }] = i;
          continue;
        }
        // Edge "first" runs b -> a and edge "second" a -> b: the loop between them is the hole.
        const size_t first = it->second, second = i; // p[first] = b, p[first+1] = a
        std::vector<P2> inner(
          p.begin() + static_cast<long>(first) + 1, p.begin() + static_cast<long>(second));
        std::vector<P2> outer(p.begin() + static_cast<long>(second) + 1, p.end());
        outer.insert(outer.end(), p.begin(), p.begin() + static_cast<long>(first));
        p = std::move(outer);
        loops.push_back(std::move(inner));
        split = true;
      }
    }
  }
}

/// Interior angle test for spikes: removes vertices whose two edges fold back onto each other.
void PruneSpikes(std::vector<P2>& p, double spikeAngleDeg)
{
  const double cosLimit = std::cos(spikeAngleDeg * M_PI / 180.0);
  bool changed = true;
  while (changed && p.size() > 3)
  {
    changed = false;
    for (size_t i = 0; i < p.size() && p.size() > 3; ++i)
    {
      const P2& a = p[(i + p.size() - 1) % p.size()];
      const P2& b = p[i];
      const P2& c = p[(i + 1) % p.size()];
      const double ux = a[0] - b[0], uy = a[1] - b[1], vx = c[0] - b[0], vy = c[1] - b[1];
      const double lu = std::hypot(ux, uy), lv = std::hypot(vx, vy);
      if (lu == 0 || lv == 0 || (ux * vx + uy * vy) / (lu * lv) > cosLimit)
      {
        p.erase(p.begin() + static_cast<long>(i));
        changed = true;
      }
    }
  }
}

/// Equal-arc-length resampling to about \a spacing between vertices.
std::vector<P2> Resample(const std::vector<P2>& p, double spacing)
{
  const size_t m = p.size();
  std::vector<double> arc(m + 1, 0.0); // arc length at vertex i (arc[m]: back at vertex 0)
  for (size_t i = 0; i < m; ++i)
  {
    arc[i + 1] = arc[i] + Distance(p[i], p[(i + 1) % m]);
  }
  const size_t n = std::max<size_t>(3, static_cast<size_t>(std::lround(arc[m] / spacing)));
  const double step = arc[m] / n;
  std::vector<P2> out;
  out.reserve(n);
  size_t e = 0;
  for (size_t k = 0; k < n; ++k)
  {
    const double s = k * step;
    while (e + 1 < m && arc[e + 1] < s)
    {
      ++e;
    }
    const double len = arc[e + 1] - arc[e];
    const double t = len > 0 ? std::min(1.0, std::max(0.0, (s - arc[e]) / len)) : 0.0;
    const P2& a = p[e];
    const P2& b = p[(e + 1) % m];
    out.push_back({ a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]) });
  }
  return out;
}

/// Vertices where the loop crosses the lines of one square grid of pitch \a pitch, common to all
/// slices: lines x = k pitch along the loop's edges that run closer to the x axis, y = k pitch
/// along the others. A rule of position rather than of arc length: the same curve on two slices
/// gets the same vertices, so their contours meet only where they part, not once an edge. Points
/// closer than half a pitch to the last one kept are dropped (where the edges turn through 45°).
std::vector<P2> GridSample(const std::vector<P2>& p, double pitch)
{
  const size_t m = p.size();
  std::vector<P2> out;
  auto keep = [&](const P2& x)
  {
    if (out.empty() || Distance(out.back(), x) >= 0.5 * pitch)
    {
      out.push_back(x);
    }
  };
  for (size_t i = 0; i < m; ++i)
  {
    const P2& a = p[i];
    const P2& b = p[(i + 1) % m];
    const int axis = std::abs(b[0] - a[0]) >= std::abs(b[1] - a[1]) ? 0 : 1;
    const double from = a[axis] / pitch, to = b[axis] / pitch;
    if (from == to)
    {
      continue;
    }
    // Grid lines in (from, to]: a crossing at a vertex counts for the edge that ends there.
    const double step = to > from ? 1.0 : -1.0;
    for (double k = to > from ? std::floor(from) + 1 : std::ceil(from) - 1;
         to > from ? k <= to : k >= to;
         k += step)
    {
      const double t = (k - from) / (to - from);
      keep({ a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]) });
    }
  }
  while (out.size() > 1 && Distance(out.back(), out.front()) < 0.5 * pitch)
  {
    out.pop_back();
  }
  return out;
}

/// Step 5 for one loop: on the grid (thin slices) unless the loop is too small to cross four of
/// its lines, else at equal arc length.
std::vector<P2> Respaced(const std::vector<P2>& p, double spacing, bool onGrid)
{
  if (onGrid)
  {
    std::vector<P2> sampled = GridSample(p, GridPitch * spacing);
    if (sampled.size() >= 4)
    {
      return sampled;
    }
  }
  return Resample(p, spacing);
}

bool SegmentsMeet(const P2& a, const P2& b, const P2& c, const P2& d)
{
  const auto pa = ToCGAL(a), pb = ToCGAL(b), pc = ToCGAL(c), pd = ToCGAL(d);
  const auto o1 = CGAL::orientation(pa, pb, pc), o2 = CGAL::orientation(pa, pb, pd);
  const auto o3 = CGAL::orientation(pc, pd, pa), o4 = CGAL::orientation(pc, pd, pb);
  if (o1 != o2 && o3 != o4)
  {
    return true; // proper crossing or an endpoint on the other segment
  }
  if (o1 == CGAL::COLLINEAR && o2 == CGAL::COLLINEAR)
  {
    // Collinear: they meet when their extents overlap.
    auto between = [](const K::Point_2& p, const K::Point_2& q, const K::Point_2& r)
    { return CGAL::collinear_are_ordered_along_line(p, r, q); };
    return between(pa, pb, pc) || between(pa, pb, pd) || between(pc, pd, pa) || between(pc, pd, pb);
  }
  return false;
}
/// Nesting by point location (a vertex of a valid loop is never on another loop), then
/// orientation by depth: even depth counter-clockwise, odd clockwise.
void OrientByDepth(std::vector<Loop>& cleaned)
{
  for (size_t i = 0; i < cleaned.size(); ++i)
  {
    int depth = 0;
    const K::Point_2 probe = ToCGAL(cleaned[i].Points[0]);
    for (size_t j = 0; j < cleaned.size(); ++j)
    {
      if (i == j)
      {
        continue;
      }
      std::vector<K::Point_2> poly;
      poly.reserve(cleaned[j].Points.size());
      for (const P2& p : cleaned[j].Points)
      {
        poly.push_back(ToCGAL(p));
      }
      if (CGAL::bounded_side_2(poly.begin(), poly.end(), probe, K()) == CGAL::ON_BOUNDED_SIDE)
      {
        ++depth;
      }
    }
    const bool ccw = vtkRAContourStack::SignedArea2(cleaned[i].Points) > 0;
    if (ccw != (depth % 2 == 0))
    {
      std::reverse(cleaned[i].Points.begin(), cleaned[i].Points.end());
    }
  }
}

} // namespace

bool vtkRAContourStack::ThinSlices(double spacing) const
{
  std::vector<double> gaps;
  for (size_t s = 1; s < this->Slices.size(); ++s)
  {
    gaps.push_back(this->Slices[s].Height - this->Slices[s - 1].Height);
  }
  if (gaps.empty())
  {
    return false;
  }
  std::nth_element(gaps.begin(), gaps.begin() + gaps.size() / 2, gaps.end());
  return gaps[gaps.size() / 2] < (1.0 - ThinSliceRounding) * spacing;
}

vtkRAContourStack::Point2 vtkRAContourStack::Quantize(const Point2& p, double quantum)
{
  if (quantum <= 0)
  {
    return p;
  }
  return { std::round(p[0] / quantum) * quantum, std::round(p[1] / quantum) * quantum };
}

double vtkRAContourStack::SignedArea2(const std::vector<Point2>& p)
{
  double a = 0.0;
  for (size_t i = 0; i < p.size(); ++i)
  {
    const Point2& u = p[i];
    const Point2& v = p[(i + 1) % p.size()];
    a += u[0] * v[1] - v[0] * u[1];
  }
  return a;
}

int vtkRAContourStack::CountIntersections(const std::vector<Loop>& loops)
{
  struct Segment
  {
    size_t Loop, Index;
  };
  std::vector<Segment> segments;
  double lo[2] = { 1e300, 1e300 }, hi[2] = { -1e300, -1e300 }, total = 0.0;
  for (size_t l = 0; l < loops.size(); ++l)
  {
    const auto& p = loops[l].Points;
    for (size_t i = 0; i < p.size(); ++i)
    {
      segments.push_back({ l, i });
      total += Distance(p[i], p[(i + 1) % p.size()]);
      for (int a = 0; a < 2; ++a)
      {
        lo[a] = std::min(lo[a], p[i][a]);
        hi[a] = std::max(hi[a], p[i][a]);
      }
    }
  }
  if (segments.empty())
  {
    return 0;
  }
  // A uniform grid of about two segments per cell keeps this near-linear.
  const double cell = std::max(1e-9, 2.0 * total / segments.size());
  const long nx = static_cast<long>((hi[0] - lo[0]) / cell) + 1;
  std::unordered_map<long, std::vector<size_t>> grid;
  auto point = [&](const Segment& s, size_t k) -> const P2&
  {
    const auto& p = loops[s.Loop].Points;
    return p[(s.Index + k) % p.size()];
  };
  for (size_t s = 0; s < segments.size(); ++s)
  {
    const P2& a = point(segments[s], 0);
    const P2& b = point(segments[s], 1);
    const long x0 = static_cast<long>((std::min(a[0], b[0]) - lo[0]) / cell);
    const long x1 = static_cast<long>((std::max(a[0], b[0]) - lo[0]) / cell);
    const long y0 = static_cast<long>((std::min(a[1], b[1]) - lo[1]) / cell);
    const long y1 = static_cast<long>((std::max(a[1], b[1]) - lo[1]) / cell);
    for (long y = y0; y <= y1; ++y)
    {
      for (long x = x0; x <= x1; ++x)
      {
        grid[y * nx + x].push_back(s);
      }
    }
  }
  std::vector<std::pair<size_t, size_t>> hits;
  for (const auto& kv : grid)
  {
    const auto& list = kv.second;
    for (size_t i = 0; i < list.size(); ++i)
    {
      for (size_t j = i + 1; j < list.size(); ++j)
      {
        const Segment& s = segments[list[i]];
        const Segment& t = segments[list[j]];
        if (s.Loop == t.Loop)
        {
          const size_t n = loops[s.Loop].Points.size();
          const size_t d = (t.Index + n - s.Index) % n;
          if (d == 1 || d == n - 1 || d == 0)
          {
            continue; // neighbours share a vertex
          }
        }
        if (SegmentsMeet(point(s, 0), point(s, 1), point(t, 0), point(t, 1)))
        {
          hits.emplace_back(std::min(list[i], list[j]), std::max(list[i], list[j]));
        }
      }
    }
  }
  std::sort(hits.begin(), hits.end());
  return static_cast<int>(std::unique(hits.begin(), hits.end()) - hits.begin());
}

void vtkRAContourStack::ToWorld(double x, double y, double h, double out[3]) const
{
  for (int i = 0; i < 3; ++i)
  {
    out[i] = x * this->U[i] + y * this->V[i] + h * this->N[i];
  }
}

namespace
{
/// The closed polylines of \a contours as loops of 3-D points (a repeated last point dropped);
/// counts those given open (closed implicitly) and those with fewer than three points (skipped).
std::vector<std::vector<std::array<double, 3>>> ReadLoops(vtkPolyData* contours,
  int& open,
  int& tooSmall,
  std::vector<int>& sliceIndices)
{
  std::vector<std::vector<std::array<double, 3>>> loops3;
  vtkNew<vtkIdList> ids;
  vtkCellArray* lines = contours->GetLines();
  // Cell data runs over vertices first, then lines.
  vtkDataArray* indices = contours->GetCellData()->GetArray(vtkRAContourSchema::SliceIndex);
  vtkIdType cell = contours->GetNumberOfVerts();
  if (indices && indices->GetNumberOfTuples() < cell + lines->GetNumberOfCells())
  {
    indices = nullptr;
  }
  lines->InitTraversal();
  for (; lines->GetNextCell(ids); ++cell)
  {
    vtkIdType n = ids->GetNumberOfIds();
    if (n > 1 && ids->GetId(0) == ids->GetId(n - 1))
    {
      --n;
    }
    else if (n > 1)
    {
      double a[3], b[3];
      contours->GetPoint(ids->GetId(0), a);
      contours->GetPoint(ids->GetId(n - 1), b);
      if (std::sqrt(vtkMath::Distance2BetweenPoints(a, b)) > 1e-6)
      {
        ++open; // closed implicitly: planar contours are loops by definition
      }
    }
    if (n < 3)
    {
      ++tooSmall;
      continue;
    }
    std::vector<std::array<double, 3>> loop(n);
    for (vtkIdType i = 0; i < n; ++i)
    {
      contours->GetPoint(ids->GetId(i), loop[i].data());
    }
    loops3.push_back(std::move(loop));
    if (indices)
    {
      sliceIndices.push_back(static_cast<int>(indices->GetComponent(cell, 0)));
    }
  }
  return loops3;
}

/// The loops' Newell normals summed, each turned to agree with the first (holes run the other
/// way round): the slices' normal when the contours do not say it.
void NewellNormal(const std::vector<std::vector<std::array<double, 3>>>& loops3, double normal[3])
{
  double sum[3] = { 0, 0, 0 }, ref[3] = { 0, 0, 0 };
  for (const auto& l : loops3)
  {
    double n[3] = { 0, 0, 0 };
    for (size_t i = 0; i < l.size(); ++i)
    {
      const auto& a = l[i];
      const auto& b = l[(i + 1) % l.size()];
      n[0] += (a[1] - b[1]) * (a[2] + b[2]);
      n[1] += (a[2] - b[2]) * (a[0] + b[0]);
      n[2] += (a[0] - b[0]) * (a[1] + b[1]);
    }
    if (ref[0] == 0 && ref[1] == 0 && ref[2] == 0)
    {
      std::copy(n, n + 3, ref);
    }
    const double sign = vtkMath::Dot(n, ref) < 0 ? -1.0 : 1.0;
    for (int k = 0; k < 3; ++k)
    {
      sum[k] += sign * n[k];
    }
  }
  std::copy(sum, sum + 3, normal);
}
}

bool vtkRAContourStack::Build(vtkPolyData* contours,
  double sliceTolerance,
  std::string& error,
  std::vector<std::string>& warnings)
{
  this->Slices.clear();
  if (!contours || contours->GetNumberOfLines() == 0)
  {
    error = "no contours in the input (it needs closed polylines)";
    return false;
  }
  // Gather the loops in 3-D first; the normal may have to be estimated from them.
  int open = 0, tooSmall = 0;
  std::vector<int> sliceIndices; // per loop, where the contours say
  const std::vector<std::vector<std::array<double, 3>>> loops3 =
    ReadLoops(contours, open, tooSmall, sliceIndices);
  if (tooSmall)
  {
    warnings.push_back(std::to_string(tooSmall) + " contours with fewer than 3 points skipped");
  }
  if (open)
  {
    warnings.push_back(std::to_string(open) +
      " contours were not closed (last point differs from the first); they were closed");
  }
  if (loops3.empty())
  {
    error = "no contour has three or more points";
    return false;
  }

  vtkDataArray* normalArray = contours->GetFieldData()->GetArray(vtkRAContourSchema::SliceNormal);
  if (normalArray && normalArray->GetNumberOfComponents() == 3 &&
    normalArray->GetNumberOfTuples() > 0)
  {
    normalArray->GetTuple(0, this->N);
  }
  else
  {
    NewellNormal(loops3, this->N);
  }
  if (vtkMath::Norm(this->N) < 1e-12)
  {
    error = "the contours span no plane (collinear points only)";
    return false;
  }
  Normalize(this->N);
  // An axis-aligned normal is made exact, so that contours drawn on a pixel grid keep their
  // exactly collinear edges in the slice frame (rounding would make them cross at random).
  for (int k = 0; k < 3; ++k)
  {
    if (std::fabs(std::fabs(this->N[k]) - 1.0) < 1e-9)
    {
      const double sign = this->N[k] < 0 ? -1.0 : 1.0;
      this->N[0] = this->N[1] = this->N[2] = 0.0;
      this->N[k] = sign;
    }
  }
  // U: the world axis least aligned with N, made orthogonal; V = N x U (right-handed frame).
  double axis[3] = { 0, 0, 0 };
  int least = 0;
  for (int k = 1; k < 3; ++k)
  {
    if (std::fabs(this->N[k]) < std::fabs(this->N[least]))
    {
      least = k;
    }
  }
  axis[least] = 1.0;
  vtkMath::Cross(this->N, axis, this->V);
  Normalize(this->V);
  vtkMath::Cross(this->V, this->N, this->U);
  Normalize(this->U);

  struct Flat
  {
    double Height;
    int Index; ///< in the contours' slice grid (0 where they do not say)
    std::vector<P2> Points;
  };
  std::vector<Flat> flats;
  std::vector<double> edges;
  double worstOffPlane = 0.0;
  for (size_t k = 0; k < loops3.size(); ++k)
  {
    const auto& l = loops3[k];
    Flat f;
    f.Index = sliceIndices.empty() ? 0 : sliceIndices[k];
    double mean = 0.0;
    for (const auto& p : l)
    {
      mean += vtkMath::Dot(p.data(), this->N);
    }
    f.Height = mean / l.size();
    for (size_t i = 0; i < l.size(); ++i)
    {
      const auto& p = l[i];
      worstOffPlane =
        std::max(worstOffPlane, std::fabs(vtkMath::Dot(p.data(), this->N) - f.Height));
      f.Points.push_back({ vtkMath::Dot(p.data(), this->U), vtkMath::Dot(p.data(), this->V) });
      edges.push_back(
        std::sqrt(vtkMath::Distance2BetweenPoints(p.data(), l[(i + 1) % l.size()].data())));
    }
    flats.push_back(std::move(f));
  }
  if (worstOffPlane > 0.1)
  {
    std::ostringstream w;
    w << "contour points lie up to " << worstOffPlane
      << " mm off their slice plane; they are projected onto it";
    warnings.push_back(w.str());
  }
  std::nth_element(edges.begin(), edges.begin() + edges.size() / 2, edges.end());
  this->MedianEdgeLength = std::max(1e-6, edges[edges.size() / 2]);

  std::sort(
    flats.begin(), flats.end(), [](const Flat& a, const Flat& b) { return a.Height < b.Height; });
  for (auto& f : flats)
  {
    if (this->Slices.empty() || f.Height - this->Slices.back().Height > sliceTolerance)
    {
      this->Slices.push_back(Slice());
      this->Slices.back().Height = f.Height;
      this->Slices.back().Index = f.Index;
    }
    Loop loop;
    loop.Points = std::move(f.Points);
    this->Slices.back().Loops.push_back(std::move(loop));
  }
  // Without the contours' indices, the slices are taken as consecutive.
  for (size_t s = 0; sliceIndices.empty() && s < this->Slices.size(); ++s)
  {
    this->Slices[s].Index = static_cast<int>(s);
  }
  return true;
}

namespace
{
using Slice = vtkRAContourStack::Slice;

/// What the repairs of a Prepare did: slices and repairs counted, the first slices' notes.
struct RepairLog
{
  int Slices = 0;
  int Repairs = 0;
  std::vector<std::string> Notes;
};

/// Duplicate points removed, keyholes split into loops, spikes pruned.
void TidyLoops(Slice& slice, double spikeAngle)
{
  std::vector<std::vector<P2>> raw;
  for (Loop& loop : slice.Loops)
  {
    RemoveDuplicates(loop.Points, 0.0);
    raw.push_back(std::move(loop.Points));
  }
  SplitKeyholes(raw);
  slice.Loops.clear();
  for (auto& points : raw)
  {
    Loop loop;
    loop.Points = std::move(points);
    slice.Loops.push_back(std::move(loop));
  }
  for (Loop& loop : slice.Loops)
  {
    double size = 0.0;
    for (const P2& p : loop.Points)
    {
      size = std::max(size, std::max(std::fabs(p[0]), std::fabs(p[1])));
    }
    RemoveDuplicates(loop.Points, 1e-9 * std::max(1.0, size));
    PruneSpikes(loop.Points, spikeAngle);
  }
}

/// The loops with three points and \a minArea at least; the others counted in \a noise.
std::vector<Loop> DropNoise(std::vector<Loop>& loops, double minArea, int& noise)
{
  std::vector<Loop> kept;
  for (Loop& loop : loops)
  {
    if (loop.Points.size() < 3 ||
      0.5 * std::fabs(vtkRAContourStack::SignedArea2(loop.Points)) < minArea)
    {
      ++noise;
      continue;
    }
    kept.push_back(std::move(loop));
  }
  return kept;
}

/// Rewrites \a loopsIn as simple disjoint loops (ra::RepairContours) and notes what was done;
/// false with \a error when they cannot be.
bool RepairLoops(const std::vector<Loop>& loopsIn,
  double height,
  double spacing,
  RepairLog& log,
  std::vector<Loop>& out,
  std::string& error)
{
  std::vector<std::vector<ra::ContourPoint>> loops;
  for (const Loop& loop : loopsIn)
  {
    loops.push_back(loop.Points);
  }
  ra::ContourRepairs repairs;
  std::string problem;
  if (!ra::RepairContours(loops, TouchGap * spacing, repairs, problem))
  {
    error = problem;
    return false;
  }
  ++log.Slices;
  log.Repairs += repairs.Total();
  if (log.Slices <= 3)
  {
    std::ostringstream r;
    r << "at " << height << " mm:";
    const std::pair<int, const char*> kinds[] = { { repairs.SelfCrossing, "crossing itself" },
      { repairs.Duplicates, "drawn twice" },
      { repairs.Overlapping, "overlapping pairs" },
      { repairs.Touching, "touching" },
      { repairs.Dropped, "without area" } };
    for (const auto& [count, what] : kinds)
    {
      if (count)
      {
        r << " " << count << " " << what;
      }
    }
    log.Notes.push_back(r.str());
  }
  std::vector<Loop> repaired;
  for (auto& points : loops)
  {
    Loop loop;
    loop.Points = std::move(points);
    RemoveDuplicates(loop.Points, 0.0);
    repaired.push_back(std::move(loop));
  }
  out = std::move(repaired);
  return true;
}

/// The loops resampled at the spacing, made finer (a half, a quarter) where contours run closer
/// than it; false when even the finest crosses (\a cleaned is then left for the caller).
bool Respace(const std::vector<Loop>& cleaned,
  const vtkRAContourStack::Options& o,
  bool onGrid,
  std::vector<Loop>& out,
  bool& finer)
{
  for (double factor : { 1.0, 0.5, 0.25 })
  {
    std::vector<Loop> resampled = cleaned;
    for (size_t i = 0; i < resampled.size(); ++i)
    {
      resampled[i].Points = Respaced(cleaned[i].Points, o.Spacing * factor, onGrid);
      for (P2& p : resampled[i].Points)
      {
        p = vtkRAContourStack::Quantize(p, o.Quantum);
      }
      RemoveDuplicates(resampled[i].Points, 0.0);
      if (vtkRAContourStack::SignedArea2(resampled[i].Points) *
          vtkRAContourStack::SignedArea2(cleaned[i].Points) <=
        0)
      {
        resampled[i].Points.clear(); // too small to keep its shape at this spacing
      }
    }
    const bool valid =
      std::all_of(
        resampled.begin(), resampled.end(), [](const Loop& l) { return l.Points.size() >= 3; }) &&
      vtkRAContourStack::CountIntersections(resampled) == 0;
    if (valid)
    {
      out = std::move(resampled);
      finer = factor < 1.0;
      return true;
    }
  }
  return false;
}

void QuantizeLoops(std::vector<Loop>& loops, double quantum)
{
  for (Loop& loop : loops)
  {
    for (P2& p : loop.Points)
    {
      p = vtkRAContourStack::Quantize(p, quantum);
    }
    RemoveDuplicates(loop.Points, 0.0);
  }
}
}

bool vtkRAContourStack::Prepare(const Options& o,
  std::string& error,
  std::vector<std::string>& warnings)
{
  const double minArea = o.MinimumArea > 0 ? o.MinimumArea : 0.25 * o.Spacing * o.Spacing;
  int noise = 0, refined = 0;
  RepairLog log;
  const bool onGrid = this->ThinSlices(o.Spacing);
  for (size_t s = 0; s < this->Slices.size(); ++s)
  {
    Slice& slice = this->Slices[s];
    TidyLoops(slice, o.SpikeAngle);
    // Loops that cross themselves, or one another once noise is gone, are repaired (the
    // slice's loops as a whole); valid slices are left exactly as they are.
    const bool selfCrossing = std::any_of(slice.Loops.begin(),
      slice.Loops.end(),
      [](const Loop& l) { return l.Points.size() >= 4 && CountIntersections({ l }) > 0; });
    std::vector<Loop> cleaned;
    bool crossing = selfCrossing;
    if (!crossing)
    {
      std::vector<Loop> loops = slice.Loops;
      const int before = noise;
      cleaned = DropNoise(loops, minArea, noise);
      crossing = CountIntersections(cleaned) > 0;
      if (crossing)
      {
        noise = before; // counted again after the repair
      }
    }
    if (crossing)
    {
      std::vector<Loop> repaired;
      if (!RepairLoops(slice.Loops, slice.Height, o.Spacing, log, repaired, error))
      {
        this->RepairedSlices = log.Slices;
        this->Repairs = log.Repairs;
        return false;
      }
      cleaned = DropNoise(repaired, minArea, noise);
    }
    if (cleaned.empty())
    {
      slice.Loops.clear();
      continue;
    }
    if (CountIntersections(cleaned) > 0)
    {
      std::ostringstream e;
      e << "the contours of the slice at " << slice.Height
        << " mm cross or touch each other or themselves, even after repair";
      error = e.str();
      this->RepairedSlices = log.Slices;
      this->Repairs = log.Repairs;
      return false;
    }
    OrientByDepth(cleaned);
    bool finer = false;
    if (Respace(cleaned, o, onGrid, slice.Loops, finer))
    {
      refined += finer;
      continue;
    }
    QuantizeLoops(cleaned, o.Quantum);
    if (CountIntersections(cleaned) > 0)
    {
      // Loops closer than the lattice pitch met once rounded to it: pulled apart.
      std::vector<Loop> repaired;
      if (!RepairLoops(cleaned, slice.Height, o.Spacing, log, repaired, error))
      {
        this->RepairedSlices = log.Slices;
        this->Repairs = log.Repairs;
        return false;
      }
      cleaned = DropNoise(repaired, minArea, noise);
      OrientByDepth(cleaned);
      QuantizeLoops(cleaned, o.Quantum);
    }
    slice.Loops = std::move(cleaned);
    ++refined;
  }
  this->RepairedSlices = log.Slices;
  this->Repairs = log.Repairs;
  if (this->RepairedSlices)
  {
    std::string notes;
    for (const std::string& note : log.Notes)
    {
      notes += (notes.empty() ? " (" : "; ") + note;
    }
    warnings.push_back("contours repaired on " + std::to_string(this->RepairedSlices) + " slices" +
      notes + (this->RepairedSlices > 3 ? "; ...)" : ")"));
  }
  if (noise)
  {
    warnings.push_back(std::to_string(noise) + " contours dropped as noise (area below " +
      std::to_string(minArea) + " mm^2 or spikes only)");
  }
  if (refined)
  {
    warnings.push_back(std::to_string(refined) +
      " slices have contours closer than the point spacing; they were re-spaced more finely");
  }
  this->Slices.erase(
    std::remove_if(
      this->Slices.begin(), this->Slices.end(), [](const Slice& s) { return s.Loops.empty(); }),
    this->Slices.end());
  if (this->Slices.empty())
  {
    error = "no contour is left after pruning";
    return false;
  }
  return true;
}

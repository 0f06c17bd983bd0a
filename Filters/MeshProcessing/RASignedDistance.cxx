// The signed distance to a closed organ surface (RAOrganContacts.h): a grid of triangles, the
// outside found once by a flood fill, and the side from angle-weighted pseudonormals.
#include "RAOrganContacts.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace ra
{
namespace
{
/// Empty cells round the surface's box, so the flood fill of the outside starts outside.
constexpr int GridPadding = 2;
}

Box BoxOf(const SurfaceMesh& mesh)
{
  Box box;
  for (const Vec3& p : mesh.Points)
  {
    box.Add(p);
  }
  return box;
}

SignedDistance::SignedDistance(const SurfaceMesh& mesh, double cell)
  : Mesh(mesh)
  , Cell(cell)
{
  this->Bounds_ = BoxOf(mesh);
  const Vec3 origin = this->Bounds_.Min - Vec3(1, 1, 1) * (GridPadding * cell);
  for (int a = 0; a < 3; ++a)
  {
    this->Dims[a] =
      static_cast<int>(std::ceil((this->Bounds_.Max[a] - this->Bounds_.Min[a]) / cell)) +
      2 * GridPadding + 1;
  }
  this->Bounds_ = { origin, origin + Vec3(this->Dims[0], this->Dims[1], this->Dims[2]) * cell };

  this->ListTriangles(origin);
  this->MarkOutside();
  this->MeasureGaps();
  this->ComputeNormals();
}

/// Each triangle is listed in every cell its box meets: two passes, counting then filling.
void SignedDistance::ListTriangles(const Vec3& origin)
{
  const SurfaceMesh& mesh = this->Mesh;
  const double cell = this->Cell;
  const size_t cells = static_cast<size_t>(this->Dims[0]) * this->Dims[1] * this->Dims[2];
  auto range = [&](const std::array<int, 3>& t, std::array<int, 3>& lo, std::array<int, 3>& hi)
  {
    const Box b = TriangleBox({ mesh.Points[t[0]], mesh.Points[t[1]], mesh.Points[t[2]] });
    for (int a = 0; a < 3; ++a)
    {
      lo[a] = std::clamp(
        static_cast<int>(std::floor((b.Min[a] - origin[a]) / cell)), 0, this->Dims[a] - 1);
      hi[a] = std::clamp(
        static_cast<int>(std::floor((b.Max[a] - origin[a]) / cell)), 0, this->Dims[a] - 1);
    }
  };
  this->Start.assign(cells + 1, 0);
  for (int pass = 0; pass < 2; ++pass)
  {
    std::vector<int> fill;
    if (pass == 1)
    {
      for (size_t c = 0; c < cells; ++c)
      {
        this->Start[c + 1] += this->Start[c];
      }
      this->Items.resize(this->Start[cells]);
      fill.assign(this->Start.begin(), this->Start.end() - 1);
    }
    for (size_t t = 0; t < mesh.Triangles.size(); ++t)
    {
      std::array<int, 3> lo, hi;
      range(mesh.Triangles[t], lo, hi);
      for (int z = lo[2]; z <= hi[2]; ++z)
        for (int y = lo[1]; y <= hi[1]; ++y)
          for (int x = lo[0]; x <= hi[0]; ++x)
          {
            const size_t c = this->Index(x, y, z);
            if (pass == 0)
            {
              ++this->Start[c + 1];
            }
            else
            {
              this->Items[fill[c]++] = static_cast<int>(t);
            }
          }
    }
  }
}

/// Empty cells reached from the padding without crossing a listed cell are outside; no surface
/// passes between two face-adjacent empty cells, so the rest are inside.
void SignedDistance::MarkOutside()
{
  const size_t cells = this->Start.size() - 1;
  this->Side.assign(cells, -1);
  for (size_t c = 0; c < cells; ++c)
  {
    if (this->Start[c + 1] > this->Start[c])
    {
      this->Side[c] = 0;
    }
  }
  std::vector<size_t> stack = { 0 };
  this->Side[0] = 1;
  while (!stack.empty())
  {
    const size_t c = stack.back();
    stack.pop_back();
    const int x = static_cast<int>(c % this->Dims[0]);
    const int y = static_cast<int>((c / this->Dims[0]) % this->Dims[1]);
    const int z = static_cast<int>(c / (static_cast<size_t>(this->Dims[0]) * this->Dims[1]));
    const int step[6][3] = {
      { 1, 0, 0 }, { -1, 0, 0 }, { 0, 1, 0 }, { 0, -1, 0 }, { 0, 0, 1 }, { 0, 0, -1 }
    };
    for (const auto& s : step)
    {
      const int nx = x + s[0], ny = y + s[1], nz = z + s[2];
      if (nx < 0 || ny < 0 || nz < 0 || nx >= this->Dims[0] || ny >= this->Dims[1] ||
        nz >= this->Dims[2])
      {
        continue;
      }
      const size_t n = this->Index(nx, ny, nz);
      if (this->Side[n] == -1)
      {
        this->Side[n] = 1;
        stack.push_back(n);
      }
    }
  }
}

/// Each cell's Chebyshev distance in cells to the nearest cell holding triangles (capped), by a
/// forward and a backward sweep: a query skips the rings it cannot find a triangle in.
void SignedDistance::MeasureGaps()
{
  const size_t cells = this->Side.size();
  this->Gap.assign(cells, 255);
  for (size_t c = 0; c < cells; ++c)
  {
    if (this->Side[c] == 0)
    {
      this->Gap[c] = 0;
    }
  }
  // The grid's outer layer is padding (no triangles), so the sweeps skip it and read their 13
  // passed neighbours at fixed offsets without bounds checks.
  const long sx = 1, sy = this->Dims[0], sz = static_cast<long>(this->Dims[0]) * this->Dims[1];
  std::vector<long> passed;
  for (int dz = -1; dz <= 0; ++dz)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx)
      {
        if (!(dz == 0 && (dy > 0 || (dy == 0 && dx >= 0))))
        {
          passed.push_back(dx * sx + dy * sy + dz * sz);
        }
      }
  unsigned char* gap = this->Gap.data();
  // The outer layer, which the sweeps skip, gets the bound every empty cell has: one ring.
  for (int z = 0; z < this->Dims[2]; ++z)
    for (int y = 0; y < this->Dims[1]; ++y)
      for (int x = 0; x < this->Dims[0]; ++x)
      {
        if (x == 0 || y == 0 || z == 0 || x == this->Dims[0] - 1 || y == this->Dims[1] - 1 ||
          z == this->Dims[2] - 1)
        {
          gap[this->Index(x, y, z)] = 1;
        }
      }
  for (int z = 1; z + 1 < this->Dims[2]; ++z)
    for (int y = 1; y + 1 < this->Dims[1]; ++y)
    {
      const long row = z * sz + y * sy;
      for (long i = row + 1; i < row + this->Dims[0] - 1; ++i)
      {
        int g = gap[i];
        for (long o : passed)
        {
          g = std::min(g, gap[i + o] + 1);
        }
        gap[i] = static_cast<unsigned char>(g);
      }
    }
  for (int z = this->Dims[2] - 2; z >= 1; --z)
    for (int y = this->Dims[1] - 2; y >= 1; --y)
    {
      const long row = z * sz + y * sy;
      for (long i = row + this->Dims[0] - 2; i >= row + 1; --i)
      {
        int g = gap[i];
        for (long o : passed)
        {
          g = std::min(g, gap[i - o] + 1);
        }
        gap[i] = static_cast<unsigned char>(g);
      }
    }
}

/// Pseudonormals: faces, edges (the two faces' sum), vertices (angle-weighted).
void SignedDistance::ComputeNormals()
{
  const SurfaceMesh& mesh = this->Mesh;
  const size_t nt = mesh.Triangles.size();
  this->FaceNormal.resize(nt);
  this->VertexNormal.assign(mesh.Points.size(), Vec3());
  std::unordered_map<uint64_t, int> faceOfEdge;
  faceOfEdge.reserve(3 * nt);
  for (size_t t = 0; t < nt; ++t)
  {
    const auto& tri = mesh.Triangles[t];
    const Vec3 &a = mesh.Points[tri[0]], &b = mesh.Points[tri[1]], &c = mesh.Points[tri[2]];
    this->FaceNormal[t] = Normalized(AreaVector(a, b, c));
    const std::array<double, 3> angle = Angles(a, b, c);
    for (int k = 0; k < 3; ++k)
    {
      this->VertexNormal[tri[k]] += this->FaceNormal[t] * angle[k];
      faceOfEdge[EdgeKey(tri[k], tri[(k + 1) % 3])] = static_cast<int>(t);
    }
  }
  for (Vec3& n : this->VertexNormal)
  {
    n = Normalized(n);
  }
  this->EdgeNormal.resize(nt);
  for (size_t t = 0; t < nt; ++t)
  {
    const auto& tri = mesh.Triangles[t];
    for (int k = 0; k < 3; ++k)
    {
      const auto twin = faceOfEdge.find(EdgeKey(tri[(k + 1) % 3], tri[k]));
      this->EdgeNormal[t][k] = Normalized(this->FaceNormal[t] +
        (twin != faceOfEdge.end() ? this->FaceNormal[twin->second] : this->FaceNormal[t]));
    }
  }
}

bool SignedDistance::MaybeWithin(const Vec3& x, double reach) const
{
  std::array<int, 3> c;
  if (!this->CellOf(x, c))
  {
    return BoxDistance2(x, this->Bounds_) <= reach * reach;
  }
  const size_t cell = this->Index(c[0], c[1], c[2]);
  // Inside, or the nearest cell holding triangles no farther than the reach.
  return this->Side[cell] == -1 || (this->Gap[cell] - 1) * this->Cell <= reach;
}

bool SignedDistance::CellOf(const Vec3& x, std::array<int, 3>& c) const
{
  for (int a = 0; a < 3; ++a)
  {
    const double f = std::floor((x[a] - this->Bounds_.Min[a]) / this->Cell);
    if (!(f >= 0 && f < this->Dims[a]))
    {
      return false;
    }
    c[a] = static_cast<int>(f);
  }
  return true;
}

void SignedDistance::ScanRing(const Vec3& x,
  const std::array<int, 3>& c,
  int ring,
  double& best,
  int& triangle,
  std::array<double, 3>& weights) const
{
  const int lo[3] = {
    std::max(c[0] - ring, 0), std::max(c[1] - ring, 0), std::max(c[2] - ring, 0)
  };
  const int hi[3] = { std::min(c[0] + ring, this->Dims[0] - 1),
    std::min(c[1] + ring, this->Dims[1] - 1),
    std::min(c[2] + ring, this->Dims[2] - 1) };
  auto scanCell = [&](int xi, int y, int z)
  {
    const size_t cell = this->Index(xi, y, z);
    for (int i = this->Start[cell]; i < this->Start[cell + 1]; ++i)
    {
      const auto& t = this->Mesh.Triangles[this->Items[i]];
      double u, v, w;
      const double d2 = ClosestPointOnTriangle(
        x, this->Mesh.Points[t[0]], this->Mesh.Points[t[1]], this->Mesh.Points[t[2]], u, v, w);
      if (d2 < best)
      {
        best = d2;
        triangle = this->Items[i];
        weights = { u, v, w };
      }
    }
  };
  // Only the shell of the ring: whole rows where y or z is on it, else its two ends in x.
  for (int z = lo[2]; z <= hi[2]; ++z)
  {
    for (int y = lo[1]; y <= hi[1]; ++y)
    {
      if (std::abs(z - c[2]) == ring || std::abs(y - c[1]) == ring)
      {
        for (int xi = lo[0]; xi <= hi[0]; ++xi)
        {
          scanCell(xi, y, z);
        }
      }
      else
      {
        if (c[0] - ring >= 0)
        {
          scanCell(c[0] - ring, y, z);
        }
        if (ring > 0 && c[0] + ring < this->Dims[0])
        {
          scanCell(c[0] + ring, y, z);
        }
      }
    }
  }
}

SignedDistance::Result SignedDistance::Query(const Vec3& x, double reach) const
{
  Result result;
  // Points within r cells of x lie in the cells up to ring r round its own.
  const int near = std::max(1, static_cast<int>(std::ceil(reach / this->Cell)));
  std::array<int, 3> c;
  if (!this->CellOf(x, c))
  {
    result.Distance = std::max(near * this->Cell, std::sqrt(BoxDistance2(x, this->Bounds_)));
    return result;
  }
  double best = HUGE_VAL;
  int triangle = -1;
  std::array<double, 3> weights{};
  const size_t cell = this->Index(c[0], c[1], c[2]);
  // No triangle lies in the rings inside the cell's gap; beyond the reach outside, a bound.
  const int first = this->Gap[cell];
  if (this->Side[cell] == 1 && first - 1 >= near)
  {
    result.Distance = (first - 1) * this->Cell;
    return result;
  }
  for (int ring = first; ring <= std::max(first, near); ++ring)
  {
    this->ScanRing(x, c, ring, best, triangle, weights);
  }
  const double covered = std::max(first, near) * this->Cell;
  if (!(best <= covered * covered) && this->Side[cell] == 1)
  {
    result.Distance = covered;
    return result;
  }
  // Cells of ring r + 1 are at least r cells away: stop once the best is nearer.
  const int rings = std::max({ this->Dims[0], this->Dims[1], this->Dims[2] });
  for (int ring = std::max(first, near) + 1;
       ring <= rings && !(best <= (ring - 1) * (ring - 1) * this->Cell * this->Cell);
       ++ring)
  {
    this->ScanRing(x, c, ring, best, triangle, weights);
  }
  const auto& t = this->Mesh.Triangles[triangle];
  const Vec3& a = this->Mesh.Points[t[0]];
  const Vec3& b = this->Mesh.Points[t[1]];
  const Vec3& d = this->Mesh.Points[t[2]];
  result.Closest = a * weights[0] + b * weights[1] + d * weights[2];
  result.Triangle = triangle;
  result.Weights = weights;
  // Ericson's closest point puts exact zeros on the weights outside the closest feature.
  const int zeros = (weights[0] == 0) + (weights[1] == 0) + (weights[2] == 0);
  if (zeros == 2)
  {
    const int k = weights[0] != 0 ? 0 : (weights[1] != 0 ? 1 : 2);
    result.Outward = this->VertexNormal[t[k]];
  }
  else if (zeros == 1)
  {
    const int opposite = weights[0] == 0 ? 0 : (weights[1] == 0 ? 1 : 2);
    result.Outward = this->EdgeNormal[triangle][(opposite + 1) % 3];
  }
  else
  {
    result.Outward = this->FaceNormal[triangle];
  }
  const double distance = std::sqrt(best);
  result.Distance = Dot(x - result.Closest, result.Outward) < 0 ? -distance : distance;
  result.Exact = true;
  return result;
}
}

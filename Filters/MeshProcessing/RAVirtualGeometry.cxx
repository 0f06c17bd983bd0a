#include "RAVirtualGeometry.h"

#include "RAIndexedMesh.h"

#include "vtkSMPTools.h"

#include <utility>

namespace ra
{
namespace
{
/// Index of control point (i, j, k), i + j + k = 4, in a quartic net.
constexpr int Index(int i, int j, int k)
{
  // Rows by k: k = 0 holds 5 points (j = 0..4), k = 1 holds 4, ...
  return (k == 0 ? 0 : (k == 1 ? 5 : (k == 2 ? 9 : (k == 3 ? 12 : 14)))) + j + 0 * i;
}

/// The normal field along edge (c, a), shared by both triangles of the edge: PN triangles'
/// quadratic normal, symmetric in its two ends.
Vec3 EdgeNormal(const Vec3& pc, const Vec3& nc, const Vec3& pa, const Vec3& na, double t)
{
  const Vec3 e = pa - pc;
  const double l2 = Norm2(e);
  const double v = l2 > 0 ? 2.0 * Dot(e, nc + na) / l2 : 0.0;
  const Vec3 mid = Normalized(nc + na - e * v);
  return Normalized(nc * ((1 - t) * (1 - t)) + mid * (2 * t * (1 - t)) + na * (t * t));
}

}

void VirtualGeometry::Build(const std::vector<Vec3>& points,
  const std::vector<std::array<int, 3>>& triangles,
  double normalRadius)
{
  this->P = points;
  this->T = triangles;
  const size_t nt = T.size();
  // Triangles around each vertex (compressed rows), in triangle order.
  this->FanStart.assign(P.size() + 1, 0);
  for (const auto& t : T)
  {
    for (int v : t)
    {
      ++FanStart[v + 1];
    }
  }
  for (size_t v = 0; v < P.size(); ++v)
  {
    FanStart[v + 1] += FanStart[v];
  }
  this->Fan.resize(3 * nt);
  {
    std::vector<int> fill(FanStart.begin(), FanStart.end() - 1);
    for (size_t f = 0; f < nt; ++f)
    {
      for (int v : T[f])
      {
        Fan[fill[v]++] = static_cast<int>(f);
      }
    }
  }

  // Angle-weighted vertex normals, on both cores: each triangle's unit normal and angles, then
  // each vertex's sum over its fan. The fan is in triangle order, so the sums are the ones a
  // pass over the triangles would make, term for term.
  std::vector<Vec3> faceNormal(nt);
  std::vector<std::array<double, 3>> faceAngles(nt);
  vtkSMPTools::For(0,
    static_cast<vtkIdType>(nt),
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType f = begin; f < end; ++f)
      {
        const auto& t = T[f];
        faceNormal[f] = Normalized(AreaVector(P[t[0]], P[t[1]], P[t[2]]));
        faceAngles[f] = Angles(P[t[0]], P[t[1]], P[t[2]]);
      }
    });
  this->N.assign(P.size(), Vec3());
  vtkSMPTools::For(0,
    static_cast<vtkIdType>(P.size()),
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType v = begin; v < end; ++v)
      {
        Vec3 sum;
        for (int k = FanStart[v]; k < FanStart[v + 1]; ++k)
        {
          const int f = Fan[k];
          const int corner = T[f][0] == v ? 0 : (T[f][1] == v ? 1 : 2);
          sum += faceNormal[f] * faceAngles[f][corner];
        }
        N[v] = Normalized(sum);
      }
    });
  double edges = 0;
  for (const auto& t : T)
  {
    for (int k = 0; k < 3; ++k)
    {
      edges += Distance(P[t[k]], P[t[(k + 1) % 3]]);
    }
  }
  this->MeanEdge = nt ? edges / (3.0 * nt) : 1.0;

  // Adjacency across edges.
  this->Neighbour = EdgeNeighbours(P.size(), T);

  // Smoothed normals: the orientation of the organ rather than of the terraces and slivers of a
  // reconstruction. Jacobi iterations of the umbrella average spread a normal over about
  // sqrt(iterations) rings of edges; each vertex's update reads only the last iteration, so the
  // cores share the vertices.
  if (normalRadius > 0)
  {
    const double rings = normalRadius / std::max(this->MeanEdge, 1e-12);
    const int iterations = std::clamp(static_cast<int>(std::ceil(rings * rings)), 1, 200);
    std::vector<Vec3> next(N.size());
    for (int i = 0; i < iterations; ++i)
    {
      vtkSMPTools::For(0,
        static_cast<vtkIdType>(P.size()),
        [&](vtkIdType begin, vtkIdType end)
        {
          for (vtkIdType v = begin; v < end; ++v)
          {
            Vec3 sum = N[v];
            for (int k = FanStart[v]; k < FanStart[v + 1]; ++k)
            {
              for (int u : T[Fan[k]])
              {
                sum += N[u];
              }
            }
            next[v] = Normalized(sum);
          }
        });
      std::swap(N, next);
    }
  }

  // Control nets are built when a patch is first evaluated: a remesh coarser than its input
  // touches a fraction of them, and all of them at once would be half a kilobyte per triangle.
  this->PatchOf.reset(new std::atomic<const Patch*>[nt]);
  for (size_t f = 0; f < nt; ++f)
  {
    this->PatchOf[f].store(nullptr, std::memory_order_relaxed);
  }
  this->Blocks.clear();
  this->BlockUsed = 0;

  this->BuildTree();
}

void VirtualGeometry::BuildTree()
{
  // The triangles in Morton order of their centroids (sorted once), then halved run by run down
  // to leaves of a few: neighbours in the order are neighbours in space, so each half is a
  // compact cluster. The boxes are made bottom-up once the tree stands.
  constexpr int LeafSize = 4;
  constexpr int BitsPerAxis = 21; // three axes in a 64-bit code
  const int nt = static_cast<int>(T.size());
  Box centres;
  std::vector<Vec3> centroid(nt);
  for (int f = 0; f < nt; ++f)
  {
    centroid[f] = (P[T[f][0]] + P[T[f][1]] + P[T[f][2]]) / 3.0;
    centres.Add(centroid[f]);
  }
  const double cells = static_cast<double>((1u << BitsPerAxis) - 1);
  const double scale = cells / std::max(centres.Side(), 1e-12);
  std::vector<std::pair<uint64_t, int>> coded(nt);
  for (int f = 0; f < nt; ++f)
  {
    uint64_t code = 0;
    for (int axis = 0; axis < 3; ++axis)
    {
      const double offset = (centroid[f][axis] - centres.Min[axis]) * scale;
      const uint64_t cell = static_cast<uint64_t>(std::clamp(offset, 0.0, cells));
      for (int bit = 0; bit < BitsPerAxis; ++bit)
      {
        code |= ((cell >> bit) & 1u) << (3 * bit + axis);
      }
    }
    coded[f] = { code, f };
  }
  std::sort(coded.begin(), coded.end());
  this->Order.resize(nt);
  for (int i = 0; i < nt; ++i)
  {
    this->Order[i] = coded[i].second;
  }
  this->Tree.clear();
  this->Tree.reserve(nt > 0 ? 2 * (nt / LeafSize + 1) : 0);
  if (nt > 0)
  {
    this->Tree.push_back({ Box(), 0, nt, -1 });
  }
  for (size_t n = 0; n < this->Tree.size(); ++n)
  {
    const int first = this->Tree[n].First, count = this->Tree[n].Count;
    if (count > LeafSize)
    {
      this->Tree[n].Child = static_cast<int>(this->Tree.size());
      this->Tree.push_back({ Box(), first, count / 2, -1 });
      this->Tree.push_back({ Box(), first + count / 2, count - count / 2, -1 });
    }
  }
  // Children come after their parent: a pass from the end meets them first.
  for (size_t n = this->Tree.size(); n-- > 0;)
  {
    TreeNode& node = this->Tree[n];
    Box bounds;
    if (node.Child < 0)
    {
      for (int i = node.First; i < node.First + node.Count; ++i)
      {
        for (int v : T[this->Order[i]])
        {
          bounds.Add(P[v]);
        }
      }
    }
    else
    {
      for (int child : { node.Child, node.Child + 1 })
      {
        bounds.Add(this->Tree[child].Bounds.Min);
        bounds.Add(this->Tree[child].Bounds.Max);
      }
    }
    node.Bounds = bounds;
  }
}

void VirtualGeometry::Nearest(const Vec3& x, Location& best, double& bestD2) const
{
  // A node is opened unless its box lies farther than the best triangle so far; ties stay open
  // (the lowest id wins them), with a margin for the rounding of the closest-point arithmetic.
  // The stack holds at most one node per level above the current one, and each split halves
  // the run: 64 levels cover any mesh.
  constexpr double Margin = 1e-9;
  constexpr size_t MaximumDepth = 64;
  if (this->Tree.empty())
  {
    return;
  }
  std::array<std::pair<int, double>, MaximumDepth + 1> stack;
  size_t size = 0;
  stack[size++] = { 0, BoxDistance2(x, this->Tree[0].Bounds) };
  while (size > 0)
  {
    const auto [index, boxD2] = stack[--size];
    if (boxD2 > bestD2 * (1 + Margin))
    {
      continue;
    }
    const TreeNode& node = this->Tree[index];
    if (node.Child < 0)
    {
      for (int i = node.First; i < node.First + node.Count; ++i)
      {
        const int t = this->Order[i];
        double u, v, w;
        const double d2 = this->ClosestOnTriangle(t, x, u, v, w);
        if (d2 < bestD2 || (d2 == bestD2 && t < best.Triangle))
        {
          bestD2 = d2;
          best = { t, u, v, w };
        }
      }
      continue;
    }
    // The nearer child last, so that it is opened first.
    const std::pair<int, double> a = { node.Child, BoxDistance2(x, this->Tree[node.Child].Bounds) };
    const std::pair<int, double> b = { node.Child + 1,
      BoxDistance2(x, this->Tree[node.Child + 1].Bounds) };
    stack[size++] = a.second <= b.second ? b : a;
    stack[size++] = a.second <= b.second ? a : b;
  }
}

const VirtualGeometry::Patch& VirtualGeometry::PatchAt(int f) const
{
  if (const Patch* built = PatchOf[f].load(std::memory_order_acquire))
  {
    return *built;
  }
  std::lock_guard<std::mutex> lock(this->Building);
  if (const Patch* built = PatchOf[f].load(std::memory_order_relaxed))
  {
    return *built; // another thread built it meanwhile
  }
  constexpr size_t blockSize = 4096;
  if (this->Blocks.empty() || this->BlockUsed == blockSize)
  {
    this->Blocks.emplace_back(new Patch[blockSize]);
    this->BlockUsed = 0;
  }
  Patch& patch = this->Blocks.back()[this->BlockUsed++];
  const Vec3 p[3] = { P[T[f][0]], P[T[f][1]], P[T[f][2]] };
  const Vec3 n[3] = { N[T[f][0]], N[T[f][1]], N[T[f][2]] };
  // Cubic PN net c[i][j][k] (i + j + k = 3): edge points in the corners' tangent planes.
  Vec3 c[4][4][4];
  auto edgePoint = [&](int i, int j)
  { return (p[i] * 2.0 + p[j] - n[i] * Dot(p[j] - p[i], n[i])) / 3.0; };
  c[3][0][0] = p[0];
  c[0][3][0] = p[1];
  c[0][0][3] = p[2];
  c[2][1][0] = edgePoint(0, 1);
  c[1][2][0] = edgePoint(1, 0);
  c[0][2][1] = edgePoint(1, 2);
  c[0][1][2] = edgePoint(2, 1);
  c[1][0][2] = edgePoint(2, 0);
  c[2][0][1] = edgePoint(0, 2);
  const Vec3 e =
    (c[2][1][0] + c[1][2][0] + c[0][2][1] + c[0][1][2] + c[1][0][2] + c[2][0][1]) / 6.0;
  const Vec3 v = (p[0] + p[1] + p[2]) / 3.0;
  c[1][1][1] = e + (e - v) * 0.5;
  // Degree elevation to quartic.
  for (int k = 0; k <= 4; ++k)
  {
    for (int j = 0; j + k <= 4; ++j)
    {
      const int i = 4 - j - k;
      Vec3 q;
      if (i > 0)
      {
        q += c[i - 1][j][k] * i;
      }
      if (j > 0)
      {
        q += c[i][j - 1][k] * j;
      }
      if (k > 0)
      {
        q += c[i][j][k - 1] * k;
      }
      patch.Net[Index(i, j, k)] = q / 4.0;
    }
  }
  // Interior points, one copy per edge: the cross-boundary control vectors of the edge's row
  // made perpendicular to the shared edge normal at the matching third of the edge.
  // Interior point m has exponent 2 at corner m; its copies serve edges (m, m+1) and (m, m+2).
  for (int m = 0; m < 3; ++m)
  {
    for (int s = 0; s < 2; ++s)
    {
      const int a = (m + 1 + s) % 3; // the edge (m, a)
      const int b = (m + 2 - s) % 3; // the far corner
      int ex[3];
      ex[m] = 2;
      ex[a] = 1;
      ex[b] = 1;
      int ref[3]; // the boundary point of the same column: one step from b toward m
      ref[m] = 3;
      ref[a] = 1;
      ref[b] = 0;
      const Vec3 qi = patch.Net[Index(ex[0], ex[1], ex[2])];
      const Vec3 qr = patch.Net[Index(ref[0], ref[1], ref[2])];
      const Vec3 nt = EdgeNormal(p[m], n[m], p[a], n[a], 1.0 / 3.0);
      const Vec3 d = qi - qr;
      patch.Interior[m][s] = qr + d - nt * Dot(d, nt);
    }
  }
  PatchOf[f].store(&patch, std::memory_order_release);
  return patch;
}

Vec3 VirtualGeometry::FrameNormal(const Location& at) const
{
  const std::vector<Vec3>& n = this->N;
  const auto& t = T[at.Triangle];
  return Normalized(n[t[0]] * at.U + n[t[1]] * at.V + n[t[2]] * at.W);
}

double VirtualGeometry::ClosestOnTriangle(int t,
  const Vec3& x,
  double& u,
  double& v,
  double& w) const
{
  return ClosestPointOnTriangle(x, P[T[t][0]], P[T[t][1]], P[T[t][2]], u, v, w);
}

VirtualGeometry::Location VirtualGeometry::Locate(const Vec3& x, int hint) const
{
  Location best;
  double bestD2 = HUGE_VAL;
  auto consider = [&](int t)
  {
    double u, v, w;
    const double d2 = this->ClosestOnTriangle(t, x, u, v, w);
    if (d2 < bestD2)
    {
      bestD2 = d2;
      best = { t, u, v, w };
      return true;
    }
    return false;
  };
  if (hint < 0 || hint >= static_cast<int>(T.size()))
  {
    this->Nearest(x, best, bestD2);
    return best;
  }
  // Walk: from the current triangle to a neighbour whenever the closest point lies on a shared
  // edge or corner and the neighbour is closer.
  consider(hint);
  for (int step = 0; step < 256; ++step)
  {
    const int t = best.Triangle;
    const double bary[3] = { best.U, best.V, best.W };
    bool moved = false;
    for (int k = 0; k < 3; ++k)
    {
      if (bary[k] >= 1 - 1e-12)
      {
        // On a corner: any triangle of its fan may be closer.
        const int v = T[t][k];
        for (int i = FanStart[v]; i < FanStart[v + 1]; ++i)
        {
          moved = consider(Fan[i]) || moved;
        }
      }
      // Edge k (corners k, k+1) holds the closest point when the far corner's weight is 0.
      else if (bary[(k + 2) % 3] <= 1e-12 && Neighbour[t][k] >= 0)
      {
        moved = consider(Neighbour[t][k]) || moved;
      }
    }
    if (!moved)
    {
      break;
    }
  }
  if (bestD2 > this->MeanEdge * this->MeanEdge)
  {
    // Far from the surface, the walk may have stopped at a local minimum: the whole mesh, with
    // the walk's triangle as the one to beat.
    this->Nearest(x, best, bestD2);
  }
  return best;
}

void VirtualGeometry::Evaluate(const Location& at, Vec3& point, Vec3& normal) const
{
  const Patch& patch = PatchAt(at.Triangle);
  const double b[3] = { at.U, at.V, at.W };
  // Blend the interior copies (Gregory): near edge (m, a) the copy serving that edge wins.
  std::array<Vec3, 15> net = patch.Net;
  for (int m = 0; m < 3; ++m)
  {
    const int a0 = (m + 1) % 3, a1 = (m + 2) % 3;
    const double w0 = b[a0], w1 = b[a1]; // copy s = 0 serves edge (m, m+1): weight of corner m+1
    const double sum = w0 + w1;
    int ex[3];
    ex[m] = 2;
    ex[a0] = 1;
    ex[a1] = 1;
    net[Index(ex[0], ex[1], ex[2])] = sum > 1e-14
      ? (patch.Interior[m][0] * w0 + patch.Interior[m][1] * w1) / sum
      : (patch.Interior[m][0] + patch.Interior[m][1]) * 0.5;
  }
  // De Casteljau down to degree 1, which gives the point and the tangent plane.
  std::array<Vec3, 15> level = net;
  for (int degree = 4; degree > 1; --degree)
  {
    std::array<Vec3, 15> next;
    for (int k = 0; k < degree; ++k)
    {
      for (int j = 0; j + k < degree; ++j)
      {
        const int i = degree - 1 - j - k;
        // Index within a net of degree (degree-1) uses the same row layout as degree 4 rows
        // would: compute a compact index.
        auto idx = [](int d, int jj, int kk)
        {
          int base = 0;
          for (int r = 0; r < kk; ++r)
          {
            base += d + 1 - r;
          }
          return base + jj;
        };
        next[idx(degree - 1, j, k)] = level[idx(degree, j, k)] * b[0] +
          level[idx(degree, j + 1, k)] * b[1] + level[idx(degree, j, k + 1)] * b[2];
        (void)i;
      }
    }
    level = next;
  }
  // Degree 1: points for corners 0 (index 0), 1 (index 1), 2 (index 2).
  const Vec3 c0 = level[0], c1 = level[1], c2 = level[2];
  point = c0 * b[0] + c1 * b[1] + c2 * b[2];
  normal = Normalized(Cross(c1 - c0, c2 - c0));
  if (Norm2(normal) == 0)
  {
    normal = Normalized(
      N[T[at.Triangle][0]] * b[0] + N[T[at.Triangle][1]] * b[1] + N[T[at.Triangle][2]] * b[2]);
  }
}
}

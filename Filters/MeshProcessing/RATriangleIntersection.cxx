// The triangle-pair test every mesh-processing check shares (RAMeshGeometry.h), in one translation
// unit because its exact branch instantiates CGAL's kernel.
#include "RAMeshGeometry.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/intersections.h>

namespace ra
{
namespace
{
using K = CGAL::Exact_predicates_inexact_constructions_kernel;

K::Point_3 ToPoint(const Vec3& x)
{
  return { x.X, x.Y, x.Z };
}

/// Closed segment pq against closed triangle abc, either of them possibly degenerate.
bool SegmentMeetsTriangle(const K::Point_3& p,
  const K::Point_3& q,
  const K::Point_3& a,
  const K::Point_3& b,
  const K::Point_3& c)
{
  if (CGAL::collinear(a, b, c))
  {
    // A triangle flattened to a segment (or a point): its longest side stands for it.
    const K::Segment_3 sides[3] = { { a, b }, { b, c }, { c, a } };
    for (const auto& side : sides)
    {
      if (p == q ? (side.is_degenerate() ? side.source() == p : side.has_on(p))
                 : (side.is_degenerate() ? K::Segment_3(p, q).has_on(side.source())
                                         : CGAL::do_intersect(K::Segment_3(p, q), side)))
      {
        return true;
      }
    }
    return false;
  }
  const K::Triangle_3 t(a, b, c);
  return p == q ? t.has_on(p) : CGAL::do_intersect(K::Segment_3(p, q), t);
}

double Norm1(const Vec3& v)
{
  return std::abs(v.X) + std::abs(v.Y) + std::abs(v.Z);
}

/// Triangles p and q sharing only corner p[a] == q[b]: is there a plane through that vertex with
/// the rest of p clearly on one side and the rest of q clearly on the other, so that they meet
/// there alone? The plane tried stands along the triangles' mean normal, between the directions
/// from the vertex to their far sides. Fan neighbours on a curved surface straddle each other's
/// planes, so the plane test lets most of them through to the exact tests; this plane separates
/// them wherever they lie apart around the vertex. False when it does not (the exact tests
/// decide then).
bool SeparatedAroundVertex(const std::array<Vec3, 3>& p, int a, const std::array<Vec3, 3>& q, int b)
{
  const Vec3& s = p[a];
  const Vec3 p1 = p[(a + 1) % 3] - s, p2 = p[(a + 2) % 3] - s;
  const Vec3 q1 = q[(b + 1) % 3] - s, q2 = q[(b + 2) % 3] - s;
  const Vec3 np = Cross(p1, p2), nq = Cross(q1, q2);
  const double lp = Norm(np), lq = Norm(nq);
  if (!(lp > 0) || !(lq > 0))
  {
    return false;
  }
  const Vec3 n = np / lp + nq / lq;
  const double nn = Norm2(n);
  if (!(nn > 1e-6))
  {
    return false; // facing opposite ways: no plane along a mean normal
  }
  auto along = [&](const Vec3& e)
  {
    const Vec3 t = e - n * (Dot(e, n) / nn);
    const double l = Norm(t);
    return l > 0 ? t / l : Vec3();
  };
  const Vec3 m = along(p1 + p2) - along(q1 + q2);
  // A margin far above the rounding of the differences and of the dot product: the plane is
  // whatever m is, so only the sides need to be certain.
  const double scale = 1e-10 * Norm1(m);
  auto above = [&](const Vec3& d) { return Dot(m, d) > scale * Norm1(d); };
  auto below = [&](const Vec3& d) { return Dot(m, d) < -scale * Norm1(d); };
  return above(p1) && above(p2) && below(q1) && below(q2);
}

/// Are points a, b, c, d certainly not coplanar? Their orientation in floating point, when its
/// magnitude exceeds an error bound (Shewchuk's orient3d bound, 7.8e-16 of the permanent, with a
/// wide margin), has the exact sign.
bool CertainlyNotCoplanar(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d)
{
  const Vec3 ad = a - d, bd = b - d, cd = c - d;
  const double det = ad.X * (bd.Y * cd.Z - bd.Z * cd.Y) + bd.X * (cd.Y * ad.Z - cd.Z * ad.Y) +
    cd.X * (ad.Y * bd.Z - ad.Z * bd.Y);
  const double permanent = std::abs(ad.X) * (std::abs(bd.Y * cd.Z) + std::abs(bd.Z * cd.Y)) +
    std::abs(bd.X) * (std::abs(cd.Y * ad.Z) + std::abs(cd.Z * ad.Y)) +
    std::abs(cd.X) * (std::abs(ad.Y * bd.Z) + std::abs(ad.Z * bd.Y));
  return std::abs(det) > 1e-14 * permanent;
}

bool ClosedTrianglesMeet(const std::array<K::Point_3, 3>& p, const std::array<K::Point_3, 3>& q)
{
  if (!CGAL::collinear(p[0], p[1], p[2]) && !CGAL::collinear(q[0], q[1], q[2]))
  {
    return CGAL::do_intersect(K::Triangle_3(p[0], p[1], p[2]), K::Triangle_3(q[0], q[1], q[2]));
  }
  for (int k = 0; k < 3; ++k)
  {
    if (SegmentMeetsTriangle(p[k], p[(k + 1) % 3], q[0], q[1], q[2]) ||
      SegmentMeetsTriangle(q[k], q[(k + 1) % 3], p[0], p[1], p[2]))
    {
      return true;
    }
  }
  return false;
}
}

TrianglePlane PlaneOf(const std::array<Vec3, 3>& t)
{
  TrianglePlane plane;
  const Vec3 e1 = t[1] - t[0], e2 = t[2] - t[0];
  plane.Normal = Cross(e1, e2);
  plane.Scale = 1e-10 * Norm1(plane.Normal);
  plane.Sides = Norm1(e1) + Norm1(e2);
  return plane;
}

bool TrianglesIntersect(const std::array<int, 3>& i,
  const std::array<Vec3, 3>& p,
  const std::array<int, 3>& j,
  const std::array<Vec3, 3>& q)
{
  return TrianglesIntersect(i, p, PlaneOf(p), j, q, PlaneOf(q));
}

bool TrianglesIntersect(const std::array<int, 3>& i,
  const std::array<Vec3, 3>& p,
  const TrianglePlane& pPlane,
  const std::array<int, 3>& j,
  const std::array<Vec3, 3>& q,
  const TrianglePlane& qPlane)
{
  int shared = 0, si[2] = { -1, -1 }, sj[2] = { -1, -1 };
  for (int a = 0; a < 3; ++a)
  {
    for (int b = 0; b < 3; ++b)
    {
      if (i[a] == j[b] && shared < 2)
      {
        si[shared] = a;
        sj[shared] = b;
        ++shared;
      }
    }
  }
  // Fast rejection: the corners of one triangle (but the shared ones) clearly on one side of the
  // other's plane, by more than floating-point error could move them. The margin takes 1-norms,
  // never below the Euclidean ones: a wider margin only sends more pairs to the exact tests, and
  // no square root is taken (this runs for every neighbour of every trial move).
  // The corners are taken in turn, and the answer is no at the first that is not clearly on
  // the side the others are (fan neighbours on a curved surface straddle each other's planes).
  auto apart = [&](const std::array<Vec3, 3>& a,
                 const std::array<Vec3, 3>& b,
                 const TrianglePlane& plane,
                 const int* skip)
  {
    const Vec3& n = plane.Normal;
    const double scale = plane.Scale, sides = plane.Sides;
    int side = 0; // +1 all above so far, -1 all below, 0 none counted yet
    for (int k = 0; k < 3; ++k)
    {
      if (k == skip[0] || k == skip[1])
      {
        continue;
      }
      const Vec3 d = a[k] - b[0];
      const double margin = scale * (Norm1(d) + sides);
      const double s = Dot(n, d);
      const int here = s > margin ? 1 : (s < -margin ? -1 : 0);
      if (here == 0 || (side != 0 && here != side))
      {
        return false;
      }
      side = here;
    }
    return side != 0;
  };
  if (shared < 2 && (apart(p, q, qPlane, si) || apart(q, p, pPlane, sj)))
  {
    return false;
  }
  const std::array<K::Point_3, 3> P = { ToPoint(p[0]), ToPoint(p[1]), ToPoint(p[2]) };
  const std::array<K::Point_3, 3> Q = { ToPoint(q[0]), ToPoint(q[1]), ToPoint(q[2]) };
  if (shared == 0)
  {
    // Closed triangles: touching counts, and so do distinct vertices at one position.
    return ClosedTrianglesMeet(P, Q);
  }
  if (shared == 1)
  {
    // Triangles meeting at a vertex meet elsewhere only where the side opposite the vertex of one
    // of them reaches the other.
    const int a = si[0], b = sj[0];
    if (SeparatedAroundVertex(p, a, q, b))
    {
      return false;
    }
    return SegmentMeetsTriangle(P[(a + 1) % 3], P[(a + 2) % 3], Q[0], Q[1], Q[2]) ||
      SegmentMeetsTriangle(Q[(b + 1) % 3], Q[(b + 2) % 3], P[0], P[1], P[2]);
  }
  // Sharing an edge uv: they overlap only folded flat onto each other, the far corners in one
  // plane with uv and on the same side of it.
  if (CertainlyNotCoplanar(p[si[0]], p[si[1]], p[3 - si[0] - si[1]], q[3 - sj[0] - sj[1]]))
  {
    return false;
  }
  const K::Point_3& u = P[si[0]];
  const K::Point_3& v = P[si[1]];
  const K::Point_3& c = P[3 - si[0] - si[1]];
  const K::Point_3& d = Q[3 - sj[0] - sj[1]];
  return CGAL::coplanar(u, v, c, d) && !CGAL::collinear(u, v, c) && !CGAL::collinear(u, v, d) &&
    CGAL::coplanar_orientation(u, v, c, d) == CGAL::POSITIVE;
}
}

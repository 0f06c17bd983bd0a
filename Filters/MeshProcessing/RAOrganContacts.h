// Contacts between the closed organ surfaces of one patient (private to the module): signed
// distance to a surface, the measures of how two organs meet, and the separation that moves the
// vertices of touching organs apart until none lies inside another and no triangles cross.
#ifndef RAOrganContacts_h
#define RAOrganContacts_h

#include "RAMeshGeometry.h"

#include <array>
#include <cstddef>
#include <functional>
#include <vector>

namespace ra
{
/// A closed, outward-oriented triangle surface.
struct SurfaceMesh
{
  std::vector<Vec3> Points;
  std::vector<std::array<int, 3>> Triangles;
};

/// The box round a surface's points.
Box BoxOf(const SurfaceMesh& mesh);

/// Signed distance to a closed, outward-oriented surface (negative inside), exact near it: the
/// closest triangle is found in a uniform grid, and the side from the angle-weighted pseudonormal
/// of the closest feature (vertex, edge or face), which is exact on a closed 2-manifold
/// (Bærentzen and Aanæs, 2005). Outside and over a cell from the surface only a lower bound is
/// returned: the side of a grid cell that no triangle enters is found once for all by a flood
/// fill from outside; inside, the distance is always exact (a deep vertex must be moved out).
class SignedDistance
{
public:
  SignedDistance(const SurfaceMesh& mesh, double cell);

  struct Result
  {
    double Distance = 0; ///< signed: negative inside
    bool Exact = false;  ///< false: outside, and Distance a lower bound (a cell or more)
    Vec3 Closest;        ///< closest surface point (Exact only)
    Vec3 Outward;        ///< unit pseudonormal at Closest (Exact only)
    int Triangle = -1;   ///< the triangle Closest lies on (Exact only)
    std::array<double, 3> Weights{}; ///< Closest's barycentric weights on it
  };

  /// The signed distance at \a x: exact inside and within \a reach (at least a cell) outside;
  /// farther outside, a lower bound.
  Result Query(const Vec3& x, double reach = 0) const;

  /// Might \a x be within \a reach of the surface, or inside it? Never false when it is; a
  /// look-up of a cell, for choosing the points worth a query.
  bool MaybeWithin(const Vec3& x, double reach) const;

  const Box& Bounds() const { return this->Bounds_; }

private:
  void ListTriangles(const Vec3& origin);
  void MarkOutside();
  void MeasureGaps();
  void ComputeNormals();

  const SurfaceMesh& Mesh;
  double Cell;
  Box Bounds_;
  std::array<int, 3> Dims{};
  std::vector<int> Start, Items;  // cell -> triangles (compressed rows)
  std::vector<signed char> Side;  // empty cell: -1 inside, +1 outside; 0: holds triangles
  std::vector<unsigned char> Gap; // rings of cells to the nearest cell holding triangles
  std::vector<Vec3> FaceNormal;   // unit
  std::vector<Vec3> VertexNormal; // angle-weighted, unit
  std::vector<std::array<Vec3, 3>> EdgeNormal; // per triangle side k (corners k, k+1)

  bool CellOf(const Vec3& x, std::array<int, 3>& c) const;
  size_t Index(int x, int y, int z) const
  {
    return (static_cast<size_t>(z) * this->Dims[1] + y) * this->Dims[0] + x;
  }
  /// Closest of the triangles in the cells at Chebyshev distance \a ring of cell \a c.
  void ScanRing(const Vec3& x,
    const std::array<int, 3>& c,
    int ring,
    double& best,
    int& triangle,
    std::array<double, 3>& weights) const;
};

/// How organ A meets organ B.
struct ContactMeasure
{
  std::size_t CrossingPairs = 0; ///< pairs of triangles, one of each, that intersect
  std::size_t AInsideB = 0;      ///< vertices of A inside B
  std::size_t BInsideA = 0;
  double MaximumDepth = 0; ///< deepest vertex of one inside the other, mm
};

/// Measures A against B (exact crossing test; vertices inside by signed distance), with each
/// organ's signed distance already built (one per organ serves all its pairs).
ContactMeasure MeasureContact(const SurfaceMesh& a,
  const SignedDistance& da,
  const SurfaceMesh& b,
  const SignedDistance& db);

/// The cell a signed distance to \a mesh is built with.
double DistanceCell(const SurfaceMesh& mesh);

/// The crack between the surfaces at points of the two labels' shared boundary: at each point,
/// how far apart the two surfaces are through it (the sum of its signed distances to them; 0
/// where they touch or overlap).
struct GapMeasure
{
  std::size_t Points = 0;
  double Mean = 0, P95 = 0, Maximum = 0; ///< mm
};
GapMeasure MeasureGap(const SurfaceMesh& a, const SurfaceMesh& b, const std::vector<Vec3>& shared);

/// Tuning of the separation.
struct SeparationTuning
{
  /// How far apart touching organs end: far above the rounding of patient coordinates stored
  /// as floats (1e-4 mm over a body) and far below a voxel, so touching organs still touch.
  double Clearance = 0.05;
  /// Rounds of pushes and crossing repairs before giving up; each round settles most of what is
  /// left, so a handful do.
  int MaximumRounds = 30;
  /// Rounds in a row that leave no fewer vertices to push and pairs crossing than the best
  /// round so far end the pushes: a separation that converges gains nearly every round, and
  /// one that does not would spend the rest of its rounds moving vertices back and forth.
  int StallRounds = 6;
  /// Rings of neighbours a push fades over (halving each ring), so a contact patch moves as one
  /// piece and its triangles keep their shape.
  int FadeRings = 2;
  /// The angle bounds every model keeps (degrees): pushes that bend triangles out of them are
  /// relaxed in the tangent plane, then the organs pushed apart again.
  double MinimumAngle = 30.0, MaximumAngle = 120.0;
  /// Relax-and-push passes, and sweeps of the relaxation in each: a pass fixes nearly all, so
  /// a few do; the last pass pushes, so the organs end apart even where angles give way.
  int RelaxPasses = 4, RelaxSweeps = 10;
  /// How far from their labels' shared boundary, and across how wide a gap, two surfaces are
  /// drawn together (mm): a voxel, the most that smoothing the contours moves a surface off it.
  /// Set from the label map's voxel size.
  double GapReach = 3.0;
  /// The gap drawing leaves (mm): a quarter voxel, half the half-voxel a crack may be, so the
  /// organs move no further from their own reconstructions than the promise needs.
  double GapLeft = 0.75;
  /// A vertex is drawn only where its normal points within 60 degrees of the other organ.
  double GapFacing = 0.5;
  /// Then the cracks left through the shared boundary's points are closed to this (mm): a
  /// tenth of a voxel, well under the half voxel a crack may be. Set from the voxel size.
  double BoundaryLeft = 0.3;
  /// Rounds of closing cracks and pushing apart: the moves asked of one vertex are averaged,
  /// so each round leaves a fraction of a crack, and a few close it.
  int BoundaryRounds = 4;
};

/// The voxel faces two organs' labels share (their centres, patient mm): where their surfaces
/// must meet.
struct SharedBoundary
{
  size_t A = 0, B = 0; ///< organs, A < B
  std::vector<Vec3> Points;
};

/// Moves vertices of \a organs (topology unchanged) until no vertex of one lies within the
/// clearance inside another and no triangles of two organs cross; each push goes out of the
/// other organ along its pseudonormal, by the depth plus the clearance. Triangles the pushes
/// bend out of the angle bounds are then relaxed, and the organs pushed apart again. Where
/// labels touch (\a shared), the two surfaces are first drawn together across their gap.
/// \a progress is called with the fraction done. Returns true when every pair is separated.
bool SeparateOrgans(std::vector<SurfaceMesh>& organs,
  const std::vector<SharedBoundary>& shared,
  const SeparationTuning& tuning,
  const std::function<void(double)>& progress = {});
}

#endif

// Fairing of a closed triangle mesh within a bound (private to the module): Taubin's λ|μ
// smoothing, each vertex kept within a distance of where it started and each move made only if
// its triangles stay within the angle bounds. Surfaces built from planar contours carry terraces
// one slice gap apart; where the surface may move is bounded by that gap, so a fairing that stays
// inside half of it removes them without leaving the data.
#ifndef RASurfaceFairing_h
#define RASurfaceFairing_h

#include "RAMeshGeometry.h"

#include <array>
#include <functional>
#include <vector>

namespace ra
{
struct FairingOptions
{
  /// λ|μ pairs. Each pair is a low-pass filter step; terraces one slice apart fade within tens.
  int Iterations = 40;
  /// mm: no vertex ends farther than this from where it started (half the slice gap).
  double MaximumDisplacement = 0;
  /// degrees: a move that would take a triangle of its star outside these (or further outside,
  /// where it already is) is not made.
  double MinimumAngle = 30, MaximumAngle = 120;
  /// Restore the enclosed volume afterwards by a common offset along the vertex normals (Taubin's
  /// filter keeps it only on average: small closed surfaces swell a little every pair).
  bool PreserveVolume = true;
  /// Where set, a smoothing move of vertex v to x is made only if this allows it too (a label
  /// map's other organs, say); the volume's offset moves every vertex.
  std::function<bool(int v, const Vec3& x)> MayMove;
};

struct FairingReport
{
  size_t Undone = 0;              ///< vertices put back where triangles came to cross
  double LargestDisplacement = 0; ///< mm
  double RoughnessBefore = 0, RoughnessAfter = 0; ///< MeanNormalDeviation, degrees
};

/// Fairs the closed, oriented surface (\a points, \a triangles) in place, within \a options'
/// bounds; the connectivity is unchanged. Triangles that come to cross one another have their
/// corners put back, so the result has no self-intersection the input did not have.
FairingReport FairSurface(std::vector<Vec3>& points,
  const std::vector<std::array<int, 3>>& triangles,
  const FairingOptions& options);

/// The mean angle, in degrees, between the normals of the triangles on either side of each
/// interior edge: 0 for a plane, small for a smooth surface, large where it is ridged.
double MeanNormalDeviation(const std::vector<Vec3>& points,
  const std::vector<std::array<int, 3>>& triangles);
}

#endif

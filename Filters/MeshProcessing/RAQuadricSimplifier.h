// Quadric-error simplification that keeps a mesh closed and manifold (paper §5.1; private to
// the module). vtkRAQuadricSimplification imports the mesh, calls SimplifyMesh and exports.
#ifndef RAQuadricSimplifier_h
#define RAQuadricSimplifier_h

#include "RAIndexedMesh.h"

#include "vtkType.h"

#include <array>
#include <functional>
#include <string>
#include <vector>

namespace ra
{
struct SimplifyOptions
{
  vtkIdType TargetFaces = 0;       ///< collapse until this many faces are left
  double MaximumError = 0;         ///< mm; no collapse moves the surface further (0: no bound)
  double MaximumNormalChange = 0;  ///< degrees a collapse may turn a face's normal by
  bool PreserveBoundary = true;    ///< boundary edges hold their place
  bool PreserveFeatures = false;   ///< edges sharper than FeatureAngle hold their place
  double FeatureAngle = 0;         ///< degrees
  bool CheckIntersections = false; ///< refuse collapses that make triangles cross
};

/// What SimplifyMesh made and refused.
struct SimplifyReport
{
  std::vector<Vec3> Points; ///< the input's, moved (collapsed ones stay, unused)
  std::vector<std::array<int, 3>> Triangles;
  vtkIdType RejectedByTopology = 0, RejectedByNormals = 0, RejectedByIntersection = 0;
  double LargestError = 0; ///< mm, of the collapses made
  /// Where the collapses stopped above the target: why, as a sentence; else empty.
  std::string Shortfall;
};

/// Collapses the edges of \a mesh cheapest first (Garland-Heckbert quadrics) until
/// \a options' target, keeping it manifold and oriented. \a progress is told the fraction
/// done and returns true to stop early.
void SimplifyMesh(IndexedMesh mesh,
  const SimplifyOptions& options,
  SimplifyReport& report,
  const std::function<bool(double)>& progress);
}

#endif

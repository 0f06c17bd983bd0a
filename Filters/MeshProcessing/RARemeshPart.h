// One closed part of a surface remeshed (paper §5.2; private to the module): advancing fronts
// from a few seeds over its virtual geometry, their improvement, and the fall-back to local
// operations where no front is mended. RARemeshing.cxx tries a part again where it falls short
// and puts the parts of a surface together.
#ifndef RARemeshPart_h
#define RARemeshPart_h

#include "RAIndexedMesh.h"
#include "RAMeshImprovement.h"
#include "RARemeshing.h"

#include "vtkType.h"

#include <array>
#include <string>
#include <vector>

namespace ra
{
/// The settings a part is remeshed with: the asked ones, and what the tries change.
struct PartSettings : ra::RemeshSettings
{
  explicit PartSettings(const ra::RemeshSettings& asked)
    : ra::RemeshSettings(asked)
  {
  }
  /// Where an earlier try left input vertices off the mesh or triangles outside the bounds:
  /// edges shortened around them.
  std::vector<ra::Vec3> RefineSpots;
  /// ImprovementOptions::OffSurfaceReach and RefillCrumples.
  double OffSurfaceReach = 0.5;
  bool RefillCrumples = true;
};

/// What remeshing one closed part gave.
struct PartRemesh
{
  std::vector<ra::Vec3> Points;
  std::vector<std::array<int, 3>> Triangles;
  ra::ImprovementResult Result;
  bool FrontCompleted = false;
  int Attempts = 0;
  vtkIdType FrontTriangles = 0, FrontCrossings = 0;
  std::string Fallback;       ///< why local operations replaced the front, if they did
  bool GaveUpGrading = false; ///< graded edges were asked, uniform ones did better
  bool Retried = false;       ///< kept from a try at another edge length
  bool Finer = false;         ///< kept from the try at FinerEdgeRatio of the edge length
  std::vector<ra::Vec3> Far;  ///< input vertices off the mesh (graded tries only)
  /// Uniform tries: the input vertices left more than FarRetryRatio of an edge off the mesh, and
  /// the farthest distance of any the pulls left off (0: none).
  std::vector<ra::Vec3> FarOff;
  double Farthest = 0;
  bool RefinedAtTips = false; ///< kept from the try with shorter edges around FarOff
  double EdgeLength = 0;      ///< of the try kept
  /// Points before MatchVolume's offset (the same triangles): parts offset into each other
  /// go back to these.
  std::vector<ra::Vec3> OnSurface;
  bool Offset = false;     ///< MatchVolume moved a vertex
  bool OffSurface = false; ///< the off-surface repairs' edits were kept (ImprovementResult)
  bool Refilled = false;   ///< crumples were filled anew (ImprovementResult)
};

/// The area of a triangle mesh (mm^2).
double SurfaceArea(const std::vector<ra::Vec3>& points,
  const std::vector<std::array<int, 3>>& triangles);

/// Fronts, their improvement, and (with \a local) the fall-back to local operations, on one
/// closed surface (one connected part, or the whole mesh). Without \a local, a surface the
/// fronts fail on comes back with Fallback said and no triangles.
PartRemesh RemeshPart(ra::IndexedMesh mesh, const PartSettings& settings, bool local);
}

#endif

// Remeshing of a closed surface (paper §5.2; private to the module): the retries where a part
// falls short (one try is RemeshPart, RARemeshPart.h: advancing fronts over the virtual geometry
// and their improvement), and the part-by-part remesh of a surface of several parts.
// vtkRAAdvancingFrontRemeshing imports the surface, calls RemeshSurface and exports what it made.
#ifndef RARemeshing_h
#define RARemeshing_h

#include "RAIndexedMesh.h"

#include "vtkType.h"

#include <array>
#include <functional>
#include <string>
#include <vector>

namespace ra
{
struct RemeshSettings
{
  double EdgeLength = 1;                        ///< mm; the largest, with Graded
  double MinimumAngle = 30, MaximumAngle = 120; ///< degrees
  int ImprovementIterations = 6;
  bool Graded = false;          ///< shorter edges where the surface curves
  double MaximumEdgeTurn = 0;   ///< radians an edge may turn the normal by, with Graded
  double MinimumEdgeLength = 0; ///< mm, with Graded
};

/// What RemeshSurface made, and its parts' reports summed.
struct RemeshReport
{
  std::vector<Vec3> Points;
  std::vector<std::array<int, 3>> Triangles;
  bool FrontCompleted = false; ///< every part's mesh comes from its fronts
  /// Triangles and self-intersections of the fronts kept, before the improvement.
  vtkIdType FrontTriangles = 0, FrontCrossings = 0;
  int Attempts = 0;                              ///< the most seeds any part tried
  vtkIdType BadTriangles = 0, Intersections = 0; ///< left in the mesh
  /// Parts kept with uniform edges though graded ones were asked, from a try 3% off the edge
  /// length, with shorter edges round tips, and at a finer edge length.
  int UniformParts = 0, RetriedParts = 0, TipRefinedParts = 0, FinerParts = 0;
  size_t SurfaceParts = 0;   ///< connected parts of the surface, specks left out
  size_t Parts = 0;          ///< parts remeshed apart (1: the surface as a whole)
  size_t Fallbacks = 0;      ///< parts where local operations replaced the fronts
  std::string FirstFallback; ///< why, for the first of them
  size_t Specks = 0;         ///< parts left out with less area than SpeckArea
  double SpeckArea = 0;      ///< mm^2: one triangle of SpeckEdge
  double SpeckEdge = 0;      ///< mm
};

/// Remeshes the closed, manifold, oriented surface \a mesh into \a report; returns the empty
/// string, or why it cannot. \a progress is told the fraction done.
std::string RemeshSurface(IndexedMesh mesh,
  const RemeshSettings& settings,
  RemeshReport& report,
  const std::function<void(double)>& progress);
}

#endif

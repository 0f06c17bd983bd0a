// Quality improvement of a mesh on a virtual geometry (paper §5.2, after the advancing front;
// private to the module): edge lengths toward a target, valence-driven flips, tangential
// smoothing, then repairs aimed at the triangles outside the angle bounds.
#ifndef RAMeshImprovement_h
#define RAMeshImprovement_h

#include "RAEditableMesh.h"
#include "RASizingField.h"

#include <tuple>

namespace ra
{
struct ImprovementOptions
{
  double EdgeLength = 1;
  /// Graded edge lengths (EdgeLength their largest); null: EdgeLength everywhere.
  const SizingField* Sizing = nullptr;
  double MinimumAngle = 30; ///< degrees
  double MaximumAngle = 120;
  int Iterations = 6; ///< rounds of split / collapse / flip / smooth
  int RepairRounds = 40;
  /// The surface being remeshed (its vertices): where one lies farther than Tolerance from the
  /// mesh, the nearest mesh vertex is pulled onto it when that keeps its star within the angle
  /// bounds. Null: no pulling.
  const std::vector<Vec3>* Input = nullptr;
  double Tolerance = 0; ///< mm
  /// The mesh has no self-intersections to begin with (CountSelfIntersections found none, as an
  /// advancing front that closed clean does): every edit keeps it so, and it is never scanned.
  bool StartsClear = false;
  /// Where triangles outside the bounds are left at the end, their corners may leave the virtual
  /// geometry by up to this fraction of their edges' mean length (0: never).
  double OffSurfaceReach = 0.5;
  /// Where clusters of triangles outside the bounds are left after the repairs, they and a few
  /// rings around them are filled anew and refined (crumples where fronts closed over a fold of
  /// their own); kept when the mesh comes out better. Once more at the end, where bands round
  /// tubes thinner than an edge are stitched anew too.
  bool RefillCrumples = true;
};

struct ImprovementResult
{
  int BadTriangles = 0;  ///< still outside the angle bounds
  int Intersections = 0; ///< pairs of triangles still cutting through each other
  int Degenerate = 0;    ///< triangles with an angle below 1 or above 179 degrees
  /// Input vertices (ImprovementOptions::Input) the mesh ends farther than the tolerance from:
  /// the tips and fins the pulls could not reach. Only ImproveMesh's own result lists them.
  std::vector<int> OffInput;
  /// The off-surface repairs (ImprovementOptions::OffSurfaceReach) left edits in the mesh: its
  /// vertices may lie off the virtual geometry, and so nearer another surface than it does.
  bool OffSurface = false;
  /// Crumples were filled anew (ImprovementOptions::RefillCrumples): the flat fills, checked
  /// against this mesh only, may come nearer another surface than the virtual geometry does.
  bool Refilled = false;

  /// Which of two meshes is better: fewer intersecting, then degenerate, then bad triangles.
  bool operator<(const ImprovementResult& o) const
  {
    return std::tie(Intersections, Degenerate, BadTriangles) <
      std::tie(o.Intersections, o.Degenerate, o.BadTriangles);
  }
};

/// Improves \a mesh in place. Every edit keeps the mesh clear of self-intersections (as the
/// mesh's own intersection test sees them); those it started with (where advancing fronts met)
/// are worked away, and the count left is returned.
ImprovementResult ImproveMesh(EditableMesh& mesh, const ImprovementOptions& options);

/// The volume a closed, consistently oriented triangle mesh encloses (mm^3; negative when its
/// triangles face inward).
double EnclosedVolume(const std::vector<Vec3>& points,
  const std::vector<std::array<int, 3>>& triangles);

/// Moves the vertices of \a mesh along the volume's gradient (its own area-weighted normals),
/// off the virtual geometry, until it encloses \a volume: a remesh's flat triangles are chords
/// under the curved surface, and on thin parts at a coarse length that loses several percent of
/// the volume. One offset for all vertices, a pass at a time; a vertex whose move would take a
/// triangle of its star outside the angle bounds (or a bad one further out), turn it, make it
/// cut through another or bring the vertex within a twentieth of an edge of a triangle it is no
/// corner of (unless it was nearer before) stays where it is, and so do the corners of knife
/// edges and folds. No edit that projects may follow. Returns the volume reached.
double MatchVolume(EditableMesh& mesh, const ImprovementOptions& options, double volume);

/// Triangles of \a mesh outside the angle bounds.
int CountBadTriangles(const EditableMesh& mesh, double minimumAngle, double maximumAngle);
}

#endif

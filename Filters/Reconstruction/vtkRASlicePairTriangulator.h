/**
 * \class vtkRASlicePairTriangulator
 * \brief The surface between two consecutive slices of contours (paper §4.3-4.4): constrained
 * Delaunay triangulation of the region between them, chordal-axis Steiner points, elevation.
 *
 * Seen from above (the xy plane of the slice frame), the surface between a lower slice A and an
 * upper slice B lies over the symmetric difference of their regions, S = A xor B: where one slice
 * has material and the other has not. Both slices' contours are inserted as constraints of one
 * CGAL constrained Delaunay triangulation; a flood fill that toggles "in A" / "in B" across each
 * constraint classifies every triangle, and the triangles of S, grouped into regions, are the
 * "remaining portions" of §4.3.
 *
 * Elevation (§4.4): the chordal axis transform of each region is sampled — midpoints of its chords
 * that join two vertices of the same slice (the chords that would otherwise leave flat triangles),
 * midpoints of long chords, and the centres of junction triangles — and inserted as Steiner
 * points; the triangulation is re-made with them. A Steiner point at xy distance dA from the
 * region's A boundary and dB from its B boundary gets the height zA + (zB - zA) dA / (dA + dB). A
 * region bounded by one slice only (a branch end, an appearing or vanishing contour, a cap) is
 * closed by a dome that rises half the slice gap above (or below) it, with an elliptic profile in
 * the normalised distance to its boundary.
 *
 * Lifting keeps every contour vertex exactly (A at zA, B at zB). Where an A and a B contour meet
 * in xy (crossings, shared vertices and edges — the caller inserts crossing points into both
 * contours first, see FindContacts), the surface there is vertical: such a vertex is two mesh
 * vertices, one per slice, and the triangulation is completed with vertical wall triangles. The
 * surface of a region is a height field over its triangles apart from those walls, so it cannot
 * intersect itself, and each contour edge is used exactly once in each direction by the two slice
 * pairs that share it: the assembled surface is closed, 2-manifold and consistently oriented, with
 * outward normals for counter-clockwise outer contours.
 *
 * Internal to vtkRAPlanarContoursToSurface (not wrapped).
 */
#ifndef vtkRASlicePairTriangulator_h
#define vtkRASlicePairTriangulator_h

#include "RapidAnatomyFiltersReconstructionModule.h"
#include "vtkRAContourStack.h"

#include <array>
#include <string>
#include <vector>

class RAPIDANATOMYFILTERSRECONSTRUCTION_EXPORT vtkRASlicePairTriangulator
{
public:
  using Loops = std::vector<vtkRAContourStack::Loop>;

  /// Points to insert into contour edges: per loop, (edge index, parameter along it, point).
  struct Insertion
  {
    size_t Loop;
    size_t Edge;
    double T;
    vtkRAContourStack::Point2 Point;
  };

  /// Finds where the contours of two slices meet in xy: first vertices of one within \a tolerance
  /// of an edge of the other; when there are none, proper crossings, whose points are quantised
  /// to the \a tolerance lattice like every contour vertex (vtkRAContourStack::Quantize). Each
  /// meeting point must become a vertex of both contours; call again after inserting, until
  /// nothing is found.
  static void FindContacts(const Loops& lower,
    const Loops& upper,
    double tolerance,
    std::vector<Insertion>& intoLower,
    std::vector<Insertion>& intoUpper);

  /// Applies insertions to loops (ids are cleared; the caller assigns them afterwards).
  static void ApplyInsertions(Loops& loops, std::vector<Insertion> insertions);

  /// Contour proximity matching (paper §4.2). A point pair votes when its xy distance is at most
  /// DistanceThreshold (T_dist) and the angle between the two contours' edge directions is below
  /// AngleThreshold (T_angle); each vote scores 1 / (d + 0.01). A point is matched when its votes
  /// reach MinimumVotes (V_min) and its score exceeds MinimumScore (S_min).
  struct Matching
  {
    bool Enabled = true;
    double DistanceThreshold = 3.0; ///< mm
    double AngleThreshold = 45.0;   ///< degrees
    int MinimumVotes = 4;
    double MinimumScore = 20.0;
  };

  /// Matched points per loop, for one side of a slice pair (computed with a spatial grid).
  static void MatchPoints(const Loops& lower,
    const Loops& upper,
    const Matching& parameters,
    std::vector<std::vector<char>>& lowerMatched,
    std::vector<std::vector<char>>& upperMatched);

  struct Result
  {
    /// Triangles: ids >= 0 are contour vertex ids, id < 0 is Steiner point -(id + 1).
    std::vector<std::array<int, 3>> Triangles;
    /// Steiner points: x, y, height.
    std::vector<std::array<double, 3>> Steiner;
    /// Regions stitched by the advancing rule (§4.3), and regions left to CDT + CAT + elevation.
    int StitchedRegions = 0;
    int OtherRegions = 0;
  };

  /// Triangulates between \a lower at \a lowerHeight and \a upper at \a upperHeight (either may be
  /// empty: a cap). \a spacing is P_spacing. Regions of the symmetric difference bounded by matched
  /// points only — one matched chain of each slice, or one matched loop of each — are stitched
  /// with the advancing rule of §4.3 when its triangles stay inside the region (else they keep
  /// the constrained Delaunay triangulation). False with \a error on a degenerate configuration.
  static bool Triangulate(const Loops& lower,
    double lowerHeight,
    const Loops& upper,
    double upperHeight,
    double spacing,
    const Matching& matching,
    Result& result,
    std::string& error);
};

#endif

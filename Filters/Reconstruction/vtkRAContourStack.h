/**
 * \class vtkRAContourStack
 * \brief Data preparation of paper §4.1: planar contours grouped into slices, rotated onto the xy
 * plane, cleaned, pruned, nested and oriented, and re-spaced.
 *
 * Steps, in order, per slice:
 * 1. Rotation onto xy: an orthonormal frame (U, V, N) with N the slice normal (field data
 *    "SliceNormal", else the mean Newell normal); a contour point p becomes
 *    (p·U, p·V) at height p·N. Contours whose heights agree to SliceTolerance form one slice.
 * 2. Cleaning: duplicate consecutive points (closer than 1e-6 of the contour's size) and the
 *    repeated closing point are removed.
 * 3. Pruning (paper §4.1 prunes irregularities without a criterion; this one is ours): a vertex
 *    whose interior angle is below SpikeAngle is a spike or the tip of a keyhole channel and is
 *    removed, repeatedly, which also collapses zero-width keyholes; afterwards a loop whose area
 *    is below MinimumArea (noise) is dropped.
 * 4. Nesting by CGAL point location (CGAL::bounded_side_2): a loop's depth is the number of loops
 * of its slice that contain it. Orientation by depth: even depth counter-clockwise (material on the
 *    left), odd depth clockwise, alternating.
 * 5. Re-spacing: each loop is resampled at equal arc length so that consecutive vertices are about
 *    Spacing apart (at least three vertices). Thin slices (ThinSlices: the median slice gap
 *    below Spacing) are sampled on one square grid common to all slices instead: a loop's vertices
 *    are its crossings with lines x = k g along edges that run closer to the x axis, y = k g
 *    along the others (the pitch g makes the mean gap Spacing). Thin slices' contours coincide
 *    with their neighbours' over long stretches; there they then share their vertices, where
 *    equal-arc vertices fall out of step and cross the neighbour's contour once an edge, each
 *    crossing a new vertex of both slices. (A loop too small to cross four grid lines is
 *    resampled at equal arc length.)
 * 6. Quantisation: vertices are rounded to a lattice of pitch Options::Quantum (1e-5 of the
 *    spacing by default), so that two distinct vertices of the stack are never closer than that
 *    and near-coincidences between slices become exact shared vertices.
 * Between 3 and 4, a slice whose loops cross themselves or one another is repaired
 *    (RAContourRepair.h: every region a loop encloses is material, identical loops merge, loops
 *    inside others are holes by depth, partly overlapping ones unite); valid slices are untouched.
 * 7. Validation: no two edges of a slice may cross or touch. A slice that re-spacing made invalid
 *    (contours closer than the spacing) is re-spaced at half and a quarter of the spacing, then
 *    kept at its cleaned input vertices; an input slice that is itself invalid is reported.
 *
 * Internal to the reconstruction filter (not wrapped).
 */
#ifndef vtkRAContourStack_h
#define vtkRAContourStack_h

#include "RapidAnatomyFiltersReconstructionModule.h"

#include <algorithm>
#include <array>
#include <cstdlib>
#include <string>
#include <vector>

class vtkPolyData;

class RAPIDANATOMYFILTERSRECONSTRUCTION_EXPORT vtkRAContourStack
{
public:
  using Point2 = std::array<double, 2>;

  struct Loop
  {
    std::vector<Point2> Points;
    std::vector<int> Ids; ///< mesh vertex ids, assigned by the caller
  };

  struct Slice
  {
    double Height = 0.0;
    /// The slice's place in the grid its contours were drawn on (their "SliceIndex", which may
    /// run either way along the normal; without it, its place among the slices). Neighbouring
    /// slices whose indices differ by more than one have empty slices between them: the organ
    /// ends above the one and starts again below the other.
    int Index = 0;
    std::vector<Loop> Loops;
  };

  struct Options
  {
    double Spacing = 1.0;     ///< P_spacing, mm
    double SpikeAngle = 12.0; ///< degrees
    double MinimumArea = 0.0; ///< mm^2; 0 means 0.25 * Spacing^2
    double Quantum = 0.0;     ///< lattice pitch of the final vertices, mm; 0: none
  };

  /// Rounds a point to the lattice of pitch \a quantum: equal lattice indices give equal doubles.
  static Point2 Quantize(const Point2& p, double quantum);

  /// Reads closed polylines; false with \a error when there is nothing usable.
  bool Build(vtkPolyData* contours,
    double sliceTolerance,
    std::string& error,
    std::vector<std::string>& warnings);

  /// Steps 2-6 above. False with \a error when a slice's contours cross even after repair.
  bool Prepare(const Options& options, std::string& error, std::vector<std::string>& warnings);

  /// The median edge length of the input contours (the automatic P_spacing).
  double GetMedianEdgeLength() const { return this->MedianEdgeLength; }

  /// Whether slices \a lower and \a upper (of Slices) are neighbours in their grid, with no
  /// empty slice between them (slices whose contours give one index are taken as neighbours).
  bool Adjacent(size_t lower, size_t upper) const
  {
    return std::abs(this->Slices[upper].Index - this->Slices[lower].Index) <= 1;
  }

  /// The grid's step between slices \a lower and \a upper: their gap over the slices it spans.
  double Step(size_t lower, size_t upper) const
  {
    const int spanned =
      std::max(1, std::abs(this->Slices[upper].Index - this->Slices[lower].Index));
    return (this->Slices[upper].Height - this->Slices[lower].Height) / spanned;
  }

  /// Patient coordinates of (x, y) at height h.
  void ToWorld(double x, double y, double h, double out[3]) const;

  /// Number of pairs of edges of one slice that cross or touch (0 for a valid slice).
  static int CountIntersections(const std::vector<Loop>& loops);

  /// Twice the signed area (positive: counter-clockwise).
  static double SignedArea2(const std::vector<Point2>& p);

  std::vector<Slice> Slices; ///< sorted by increasing height
  /// What the last Prepare repaired: slices whose contours crossed or touched, and repairs made.
  int RepairedSlices = 0;
  int Repairs = 0;
  double U[3] = { 1, 0, 0 };
  double V[3] = { 0, 1, 0 };
  double N[3] = { 0, 0, 1 };

private:
  /// Whether the median gap between neighbouring slices is below \a spacing: thin slices,
  /// whose contours coincide with their neighbours' over long stretches (step 5 samples them on
  /// the grid).
  bool ThinSlices(double spacing) const;

  double MedianEdgeLength = 1.0;
};

#endif

/**
 * \class vtkRAPlanarContoursToSurface
 * \brief Closed planar contours on parallel slices → one watertight triangle surface (paper §4).
 *
 * The input is what vtkRALabelMapToContours or vtkRARTStructReader produce: closed polylines,
 * slice by slice, in patient millimetres, with field data "SliceNormal" (estimated from the
 * contours when absent). Slices need not be axial or evenly spaced.
 *
 * 1. Data preparation (§4.1, vtkRAContourStack): rotation onto xy, cleaning, pruning of spikes,
 *    keyholes and noise, CGAL-based nesting and orientation by nesting depth, re-spacing to
 *    PointSpacing (P_spacing).
 * 2. Contact points: where contours of adjacent slices cross or touch in xy, the meeting point is
 *    inserted into both, so that neighbouring slice pairs share every vertex (no T-junctions).
 * 3. For every pair of consecutive slices, and for a virtual empty slice beyond the first and the
 *    last (the caps): constrained Delaunay triangulation of the region between them, chordal-axis
 *    Steiner points, elevation (§4.3-4.4, vtkRASlicePairTriangulator). Branching, holes, several
 *    components, and contours that appear or vanish mid-stack are all regions of that
 *    triangulation; contours without a partner close with a dome half a slice gap high.
 *    Where the contours' "SliceIndex" (a label map's slice numbers) skips slices between two
 *    neighbours, the organ is absent there: each of the two is capped like the first and the
 *    last, half a slice step beyond it, and no contacts are sought between them.
 * 4. Assembly: every re-spaced contour vertex is a mesh vertex, so each slice's cross-section of
 *    the surface is its input contour.
 *
 * The output is closed, 2-manifold, outward-oriented and free of self-intersections (asserted by
 * the tests with vtkRAMeshQuality). A single slice gives a thin closed slab (two domes). Slice
 * pairs are triangulated in parallel (vtkSMPTools).
 */
#ifndef vtkRAPlanarContoursToSurface_h
#define vtkRAPlanarContoursToSurface_h

#include "RapidAnatomyFiltersReconstructionModule.h"
#include "vtkPolyDataAlgorithm.h"

class RAPIDANATOMYFILTERSRECONSTRUCTION_EXPORT vtkRAPlanarContoursToSurface
  : public vtkPolyDataAlgorithm
{
public:
  static vtkRAPlanarContoursToSurface* New();
  vtkTypeMacro(vtkRAPlanarContoursToSurface, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// P_spacing: distance between re-spaced contour vertices, mm. 0 (default) uses the median edge
  /// length of the input contours, about the in-plane pixel size for label-map contours.
  vtkSetClampMacro(PointSpacing, double, 0.0, 100.0);
  vtkGetMacro(PointSpacing, double);
  ///@}

  ///@{
  /// Contours whose plane positions differ by less than this (mm) are one slice. Default 0.01.
  vtkSetClampMacro(SliceTolerance, double, 1e-6, 10.0);
  vtkGetMacro(SliceTolerance, double);
  ///@}

  ///@{
  /// Pruning: vertices with an interior angle below this (degrees) are spikes. Default 12.
  vtkSetClampMacro(SpikeAngle, double, 0.0, 60.0);
  vtkGetMacro(SpikeAngle, double);
  ///@}

  ///@{
  /// Pruning: contours with a smaller area (mm^2) are noise. 0 (default): PointSpacing^2 / 4.
  vtkSetClampMacro(MinimumContourArea, double, 0.0, 1e6);
  vtkGetMacro(MinimumContourArea, double);
  ///@}

  ///@{
  /// Gap used for the caps of a single-slice input (mm). 0 (default): 2 x PointSpacing.
  vtkSetClampMacro(SingleSliceThickness, double, 0.0, 100.0);
  vtkGetMacro(SingleSliceThickness, double);
  ///@}

  ///@{
  /// Contour proximity matching (§4.2): a pair of points of adjacent slices votes when its xy
  /// distance is at most MatchDistanceFactor x P_spacing (T_dist; default 3) and their edge
  /// directions differ by less than MatchAngle degrees (T_angle; default 45); each vote scores
  /// 1 / (d + 0.01). Points with at least MinimumVotes votes (V_min; default 4) and a score above
  /// MinimumScore (S_min; default 20) are matched; regions bounded by matched points only are
  /// stitched with the advancing rule (§4.3). AdvancingRule off leaves every region to the CDT.
  vtkSetClampMacro(MatchDistanceFactor, double, 0.0, 100.0);
  vtkGetMacro(MatchDistanceFactor, double);
  vtkSetClampMacro(MatchAngle, double, 0.0, 180.0);
  vtkGetMacro(MatchAngle, double);
  vtkSetClampMacro(MinimumVotes, int, 1, 1000);
  vtkGetMacro(MinimumVotes, int);
  vtkSetClampMacro(MinimumScore, double, 0.0, 1e9);
  vtkGetMacro(MinimumScore, double);
  vtkSetMacro(AdvancingRule, bool);
  vtkGetMacro(AdvancingRule, bool);
  vtkBooleanMacro(AdvancingRule, bool);
  ///@}

  ///@{
  /// After an update: slice-pair regions stitched by the advancing rule, and the others (CDT,
  /// chordal axis, elevation).
  vtkGetMacro(StitchedRegions, int);
  vtkGetMacro(OtherRegions, int);
  ///@}

  /// The spacing actually used by the last update (PointSpacing or the automatic value).
  vtkGetMacro(EffectivePointSpacing, double);

protected:
  vtkRAPlanarContoursToSurface() = default;
  ~vtkRAPlanarContoursToSurface() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double PointSpacing = 0.0;
  double SliceTolerance = 0.01;
  double SpikeAngle = 12.0;
  double MinimumContourArea = 0.0;
  double SingleSliceThickness = 0.0;
  double EffectivePointSpacing = 0.0;
  double MatchDistanceFactor = 3.0;
  double MatchAngle = 45.0;
  int MinimumVotes = 4;
  double MinimumScore = 20.0;
  bool AdvancingRule = true;
  int StitchedRegions = 0;
  int OtherRegions = 0;

private:
  vtkRAPlanarContoursToSurface(const vtkRAPlanarContoursToSurface&) = delete;
  void operator=(const vtkRAPlanarContoursToSurface&) = delete;
};

#endif

/**
 * \class vtkRAAdvancingFrontRemeshing
 * \brief Remeshes a closed surface into well-shaped triangles of a target size, with points on a
 * smooth "virtual geometry" over the input (paper §5.2).
 *
 * 1. Virtual geometry: per input triangle a cubic PN patch from the vertex positions and normals,
 *    degree-elevated to quartic with rational Gregory-style interior points (neighbouring
 *    patches share their edges; tangent planes agree along them).
 * 2. Advancing front: a seed triangle at an arbitrary point; a front of mesh edges (shortest
 *    first) grows triangles toward TargetEdgeLength, each new point placed on the virtual
 *    geometry. A front edge closes against a neighbouring front edge when the angle between them
 *    is small, or connects to a nearby front vertex (which splits the front in two, or merges two
 *    fronts); a candidate triangle is taken only if it crosses no front edge and covers no front
 *    vertex. The mesh is complete when the front is empty.
 * 3. Quality improvement on the virtual geometry: edge splits and collapses toward the target
 *    length, valence-driven flips, tangential smoothing; mesh vertices pulled onto the input's
 *    vertices that lie more than 0.4 edge away (thin features the target length would cut
 *    across), where their stars keep their shape; then repairs aimed at the triangles
 *    outside [MinimumAngle, MaximumAngle] (angle-improving flips, smoothing of their vertices,
 *    collapse of slivers, splits of caps) until none is left or no repair helps, and a
 *    randomised search. Where triangles outside the bounds are left after that (on folds of
 *    fins thinner than an edge, where no point on the surface gives a star good angles), their
 *    corners may leave the virtual geometry by up to half an edge, never nearer than a twentieth
 *    of an edge to another triangle than before.
 *
 * Where fronts meet, triangles may cut through each other; the improvement works them away
 * (vertex moves, collapses and removals, splits that bring the triangles closer to the virtual
 * geometry where two sheets of the surface come within the target length, and folds wider than
 * one vertex's star filled anew). Fronts from up to four seeds are tried until one closes clean;
 * failing that, those that closed are improved, fewest crossings first, until one comes out
 * clear. If no front completes, or every front's mesh still cuts through itself after the
 * improvement, the improvement runs on the input itself instead (GetAdvancingFrontCompleted()
 * is then false and a warning says so): every edit keeps a mesh clear, so a clear input gives a
 * clear output.
 *
 * A part whose fronts all fail (they close handles narrower than an edge, and the genus check
 * turns them down) and whose remesh by local operations keeps triangles outside the bounds is
 * remeshed again at half the edge length, and kept if that does better (GetFinerParts): such a
 * part then has more faces than asked. A clean uniform part that leaves an input vertex more
 * than 0.6 edge off (a tip or fin thinner than an edge, which the pulls onto the input missed)
 * is remeshed once more with shorter edges around such vertices, and kept if that is clean too
 * and comes closer (GetTipRefinedParts); only where its fronts completed. Remeshed part by part,
 * a part whose vertices left the surface into another part is remeshed again on its surface.
 *
 * A surface of several parts that does not come out clean and within the bounds as a whole is
 * remeshed part by part, which is kept when it does better; one with a part smaller than 40
 * triangles of TargetEdgeLength goes part by part from the start. There, a part with less area than
 * 40 triangles of TargetEdgeLength is remeshed at the edge length that gives it 40 (at least a
 * tenth of TargetEdgeLength): at the asked length it would be a few slivers, far from its shape
 * and from the bounds. A part with less area than one triangle of a tenth of TargetEdgeLength
 * (one flattened onto a line included) is left out, with a warning.
 *
 * Input: a closed, 2-manifold, consistently oriented triangle mesh (the output of the
 * reconstruction or of vtkRAQuadricSimplification); anything else is an error. Point and cell
 * data are not carried over.
 */
#ifndef vtkRAAdvancingFrontRemeshing_h
#define vtkRAAdvancingFrontRemeshing_h

#include "RapidAnatomyFiltersMeshProcessingModule.h"
#include "vtkPolyDataAlgorithm.h"

class RAPIDANATOMYFILTERSMESHPROCESSING_EXPORT vtkRAAdvancingFrontRemeshing
  : public vtkPolyDataAlgorithm
{
public:
  static vtkRAAdvancingFrontRemeshing* New();
  vtkTypeMacro(vtkRAAdvancingFrontRemeshing, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Edge length to aim at, mm. 0 (default): from TargetNumberOfFaces, or else the input's mean
  /// edge length.
  vtkSetClampMacro(TargetEdgeLength, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(TargetEdgeLength, double);
  ///@}

  ///@{
  /// Face count to aim at when TargetEdgeLength is 0 (the edge length of equilateral triangles
  /// of that count covering the input's area). 0 (default): not used.
  vtkSetClampMacro(TargetNumberOfFaces, vtkIdType, 0, VTK_ID_MAX);
  vtkGetMacro(TargetNumberOfFaces, vtkIdType);
  ///@}

  ///@{
  /// Grade the edge length by curvature (an option of ours: the paper's edge length is uniform;
  /// ra::SizingField). At each vertex of the input the length is MaximumEdgeTurn (radians) over
  /// the fastest turn, per mm, of the virtual geometry's normals toward the vertices half an edge
  /// to an edge away, between MinimumEdgeLengthRatio times the target edge length and the target
  /// itself, and it grows by at most 0.3 mm per mm along the surface. Tubes, fins and rims thinner
  /// than the target are then gone round rather than cut across (docs/benchmarks.md has both
  /// meshes' figures). A part whose graded mesh keeps triangles outside the angle bounds, or whose
  /// graded fronts fail, is remeshed with uniform edges too and the better mesh kept
  /// (GetUniformParts). Default off. Graded, the mesh has more faces than TargetNumberOfFaces asks
  /// (which sets the largest edge).
  vtkSetMacro(GradeByCurvature, bool);
  vtkGetMacro(GradeByCurvature, bool);
  vtkBooleanMacro(GradeByCurvature, bool);
  vtkSetClampMacro(MaximumEdgeTurn, double, 1.0, 90.0);
  vtkGetMacro(MaximumEdgeTurn, double);
  vtkSetClampMacro(MinimumEdgeLengthRatio, double, 0.05, 1.0);
  vtkGetMacro(MinimumEdgeLengthRatio, double);
  ///@}

  ///@{
  /// Angle bounds the improvement works toward, degrees. Defaults 30 and 120.
  vtkSetClampMacro(MinimumAngle, double, 0.0, 60.0);
  vtkGetMacro(MinimumAngle, double);
  vtkSetClampMacro(MaximumAngle, double, 60.0, 180.0);
  vtkGetMacro(MaximumAngle, double);
  ///@}

  ///@{
  /// Rounds of the length/valence/smoothing improvement. Default 6.
  vtkSetClampMacro(ImprovementIterations, int, 0, 100);
  vtkGetMacro(ImprovementIterations, int);
  ///@}

  /// What the last update did.
  struct Report
  {
    /// Every part's mesh comes from its fronts (false: local operations replaced them
    /// somewhere, and a warning says so).
    bool AdvancingFrontCompleted = false;
    double EffectiveEdgeLength = 0; ///< mm
    /// Seeds tried (1 when the first front was clean), and the triangles and
    /// self-intersections of the front kept, before the improvement (0 and 0 when none was).
    int AdvancingFrontAttempts = 0;
    vtkIdType FrontTriangles = 0;
    vtkIdType FrontSelfIntersections = 0;
    vtkIdType RemainingBadTriangles = 0;
    /// Pairs of triangles that cut through each other in the output: 0 unless the input had
    /// some.
    vtkIdType RemainingSelfIntersections = 0;
    /// With GradeByCurvature: the parts (connected pieces) remeshed with uniform edges after
    /// all, because the graded ones fell short and the uniform ones did better.
    int UniformParts = 0;
    /// Parts whose mesh comes from a try at an edge length 3% off the target: at the target
    /// they kept triangles outside the bounds (where fronts meet changes with the length).
    int RetriedParts = 0;
    /// Parts whose uniform mesh left input vertices more than 0.6 edge off (a tip or fin
    /// thinner than an edge): their mesh comes from a try with shorter edges around those
    /// vertices, which was clean too and came closer.
    int TipRefinedParts = 0;
    /// Parts whose fronts failed and whose local remesh kept triangles outside the bounds:
    /// their mesh comes from a try at half the edge length, which did better, and has more
    /// faces than asked.
    int FinerParts = 0;
  };
  const Report& GetReport() const { return this->LastReport; }

  ///@{
  /// The report's fields one by one, for Python and ParaView.
  bool GetAdvancingFrontCompleted() const { return this->LastReport.AdvancingFrontCompleted; }
  double GetEffectiveEdgeLength() const { return this->LastReport.EffectiveEdgeLength; }
  vtkIdType GetFrontTriangles() const { return this->LastReport.FrontTriangles; }
  int GetAdvancingFrontAttempts() const { return this->LastReport.AdvancingFrontAttempts; }
  vtkIdType GetFrontSelfIntersections() const { return this->LastReport.FrontSelfIntersections; }
  vtkIdType GetRemainingBadTriangles() const { return this->LastReport.RemainingBadTriangles; }
  vtkIdType GetRemainingSelfIntersections() const
  {
    return this->LastReport.RemainingSelfIntersections;
  }
  int GetUniformParts() const { return this->LastReport.UniformParts; }
  int GetRetriedParts() const { return this->LastReport.RetriedParts; }
  int GetTipRefinedParts() const { return this->LastReport.TipRefinedParts; }
  int GetFinerParts() const { return this->LastReport.FinerParts; }
  ///@}

protected:
  vtkRAAdvancingFrontRemeshing() = default;
  ~vtkRAAdvancingFrontRemeshing() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double TargetEdgeLength = 0.0;
  vtkIdType TargetNumberOfFaces = 0;
  double MinimumAngle = 30.0;
  double MaximumAngle = 120.0;
  int ImprovementIterations = 6;
  bool GradeByCurvature = false;
  double MaximumEdgeTurn = 45.0;
  double MinimumEdgeLengthRatio = 0.5;

  Report LastReport;

private:
  vtkRAAdvancingFrontRemeshing(const vtkRAAdvancingFrontRemeshing&) = delete;
  void operator=(const vtkRAAdvancingFrontRemeshing&) = delete;
};

#endif

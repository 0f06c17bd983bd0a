/**
 * \class vtkRAQuadricSimplification
 * \brief Quadric-error edge-collapse simplification that keeps a mesh 2-manifold, unfolded and
 * free of self-intersections (paper §5.1, after Garland and Heckbert 1997).
 *
 * Every vertex carries the area-weighted quadric of the planes of its triangles; edges are
 * collapsed cheapest first to the point that minimises the summed quadric. The order is kept in
 * passes rather than in a heap: each pass orders the edges by cost (a counting sort on the cost's
 * leading bits) and takes them in turn, deferring to the next pass only the edges of the vertices
 * that have just moved, whose costs changed. Every other edge's cost is still exact when its
 * turn comes, so the order is the one-at-a-time greedy order up to those deferrals, and a pass is
 * a few linear sweeps over compact arrays instead of scattered heap updates (on a 183k-face
 * liver: 11 passes, and a Hausdorff error no worse than the heap's).
 *
 * Unlike the original method, which may join unconnected parts, a collapse is taken only when it
 * keeps the surface what the reconstruction made it (as the paper requires):
 *  - the link condition holds (the two end points share exactly the neighbours of the edge's
 *    triangles), so the mesh stays 2-manifold and its genus does not change;
 *  - no triangle's normal turns by more than MaximumNormalChange (no fold-overs);
 *  - no new triangle intersects another triangle (checked against a uniform grid of triangles).
 * A rejected collapse is retried once a collapse has changed its neighbourhood, and all of them
 * once more when nothing else is left.
 *
 * The target is a face count (TargetNumberOfFaces), a ratio of the input's (TargetReduction) or
 * an error bound (MaximumError, mm: the root-mean-square distance of a new vertex to the original
 * planes merged into it); whichever stops first wins. Boundary edges of open meshes and, with
 * PreserveFeatures, edges sharper than FeatureAngle are held by added perpendicular-plane
 * quadrics.
 *
 * Input: a manifold, consistently oriented triangle mesh (closed or with boundaries). Points at
 * identical coordinates are merged and triangles with a repeated corner dropped (warnings say how
 * many); cells other than triangles, NaN coordinates and non-manifold edges or vertices are
 * errors. Point and cell data are not carried over (the vertices are new). When the target cannot
 * be reached (the topology allows no further valid collapse), the output is the smallest valid
 * mesh and a warning says so.
 */
#ifndef vtkRAQuadricSimplification_h
#define vtkRAQuadricSimplification_h

#include "RapidAnatomyFiltersMeshProcessingModule.h"
#include "vtkPolyDataAlgorithm.h"

class RAPIDANATOMYFILTERSMESHPROCESSING_EXPORT vtkRAQuadricSimplification
  : public vtkPolyDataAlgorithm
{
public:
  static vtkRAQuadricSimplification* New();
  vtkTypeMacro(vtkRAQuadricSimplification, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Stop at this many triangles. 0 (default): not used. Values 1-3 are errors (no closed
  /// surface has fewer than 4 triangles).
  vtkSetClampMacro(TargetNumberOfFaces, vtkIdType, 0, VTK_ID_MAX);
  vtkGetMacro(TargetNumberOfFaces, vtkIdType);
  ///@}

  ///@{
  /// Stop when the face count has dropped by this fraction of the input's (0.9 keeps 10%).
  /// 0 (default): not used.
  vtkSetClampMacro(TargetReduction, double, 0.0, 1.0);
  vtkGetMacro(TargetReduction, double);
  ///@}

  ///@{
  /// Collapse only while the new vertex lies within this RMS distance (mm) of the original planes
  /// it replaces. 0 (default): no bound. With no target at all, the filter copies its input.
  vtkSetClampMacro(MaximumError, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(MaximumError, double);
  ///@}

  ///@{
  /// Largest turn of any triangle's normal that a collapse may cause, degrees. Default 60.
  vtkSetClampMacro(MaximumNormalChange, double, 1.0, 179.0);
  vtkGetMacro(MaximumNormalChange, double);
  ///@}

  ///@{
  /// Reject collapses that make a triangle intersect another. Default on.
  vtkSetMacro(PreventSelfIntersections, bool);
  vtkGetMacro(PreventSelfIntersections, bool);
  vtkBooleanMacro(PreventSelfIntersections, bool);
  ///@}

  ///@{
  /// Keep boundary edges of open meshes in place (heavily weighted boundary quadrics). Default on.
  vtkSetMacro(PreserveBoundary, bool);
  vtkGetMacro(PreserveBoundary, bool);
  vtkBooleanMacro(PreserveBoundary, bool);
  ///@}

  ///@{
  /// Keep sharp edges (dihedral angle above FeatureAngle, degrees, default 60). Default off:
  /// organs have no creases, and the terraces of a reconstruction are not features.
  vtkSetMacro(PreserveFeatures, bool);
  vtkGetMacro(PreserveFeatures, bool);
  vtkBooleanMacro(PreserveFeatures, bool);
  vtkSetClampMacro(FeatureAngle, double, 0.0, 180.0);
  vtkGetMacro(FeatureAngle, double);
  ///@}

  ///@{
  /// Summary of the last update: faces in and out, collapses rejected by each rule, and the
  /// largest error (mm, as MaximumError measures it) of a collapse taken.
  vtkGetMacro(NumberOfInputFaces, vtkIdType);
  vtkGetMacro(NumberOfOutputFaces, vtkIdType);
  vtkGetMacro(RejectedByTopology, vtkIdType);
  vtkGetMacro(RejectedByNormals, vtkIdType);
  vtkGetMacro(RejectedByIntersection, vtkIdType);
  vtkGetMacro(LargestError, double);
  ///@}

protected:
  vtkRAQuadricSimplification() = default;
  ~vtkRAQuadricSimplification() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  vtkIdType TargetNumberOfFaces = 0;
  double TargetReduction = 0.0;
  double MaximumError = 0.0;
  double MaximumNormalChange = 60.0;
  bool PreventSelfIntersections = true;
  bool PreserveBoundary = true;
  bool PreserveFeatures = false;
  double FeatureAngle = 60.0;

  vtkIdType NumberOfInputFaces = 0;
  vtkIdType NumberOfOutputFaces = 0;
  vtkIdType RejectedByTopology = 0;
  vtkIdType RejectedByNormals = 0;
  vtkIdType RejectedByIntersection = 0;
  double LargestError = 0.0;

private:
  vtkRAQuadricSimplification(const vtkRAQuadricSimplification&) = delete;
  void operator=(const vtkRAQuadricSimplification&) = delete;
};

#endif

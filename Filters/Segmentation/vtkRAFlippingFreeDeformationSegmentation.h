/**
 * \class vtkRAFlippingFreeDeformationSegmentation
 * \brief Organ segmentation by iterative Laplacian deformation of a closed surface with flipping
 * avoidance (paper §3, second method; §7 uses it for livers, from a mixture-of-Gaussians start).
 *
 * The initial segmentation (input 1) becomes a closed surface (planar contours, the §4
 * reconstruction and a quadric simplification to TargetEdgeLength). Every iteration then:
 *  1. finds, for each vertex, where the organ's boundary lies along its normal: the CT (smoothed
 *     by SmoothingSigma) is sampled within SearchDistance on both sides (three sigmas further
 *     inward) for the nearest change between organ-like (within IntensityTolerance robust
 *     standard deviations of the organ's intensity, measured inside the initial segmentation)
 *     and not organ-like intensity; the target is the edge of the blurred step there, where the
 *     profile crosses halfway between the organ's level and the level two sigmas beyond the
 *     edge (the band's edge alone lies up to two sigmas inside a clear edge); a vertex with no
 *     change in reach moves half the reach toward it;
 *  2. solves a Laplacian deformation (Eigen sparse Cholesky): minimise
 *     Stiffness·|L x|² + Σ w_i |x_i − target_i|², so the surface follows the targets under a
 *     smoothness constraint (uniform Laplacian L, w_i lower where no boundary was found);
 *  3. avoids flips before accepting the step: a triangle whose normal would turn by more than
 *     90° (or collapse) has its vertices' moves halved until none does, and a step after which
 *     the surface would intersect itself (exact triangle tests, ra::FindIntersectingTriangles)
 *     has the moves of the triangles involved, and of a ring around them wider each round, held
 *     back, or is refused.
 * It stops after MaximumIterations or when the mean move falls below a twentieth of a voxel.
 *
 * Output 0: the surface's interior as a uint8 label map on the CT's grid, with the voxels the
 * organ half fills at its edge added (ra::seg::AddPartialVolumeBoundary). Output 1: the deformed
 * surface (closed, 2-manifold, outward oriented, without self-intersections), patient LPS mm.
 */
#ifndef vtkRAFlippingFreeDeformationSegmentation_h
#define vtkRAFlippingFreeDeformationSegmentation_h

#include "RapidAnatomyFiltersSegmentationModule.h"
#include "vtkRAOrganSegmentation.h"

class vtkPolyData;
class vtkRAOrganPreset;

class RAPIDANATOMYFILTERSSEGMENTATION_EXPORT vtkRAFlippingFreeDeformationSegmentation
  : public vtkRAOrganSegmentation
{
public:
  static vtkRAFlippingFreeDeformationSegmentation* New();
  vtkTypeMacro(vtkRAFlippingFreeDeformationSegmentation, vtkRAOrganSegmentation);
  void PrintSelf(ostream& os, vtkIndent indent) override;
  // SmoothingSigma (vtkRAOrganSegmentation): Gaussian smoothing of the CT; default 2 mm here.

  /// The initial segmentation (input 1) whose surface is deformed.
  void SetInitialSegmentationConnection(vtkAlgorithmOutput* output);
  void SetInitialSegmentationData(vtkImageData* labels);

  /// The deformed surface (output 1).
  vtkPolyData* GetSurfaceOutput();

  ///@{
  /// Mean edge length of the deformed surface, mm; 0 (default): twice the largest voxel size.
  vtkSetClampMacro(TargetEdgeLength, double, 0.0, 100.0);
  vtkGetMacro(TargetEdgeLength, double);
  ///@}

  ///@{
  /// How far along its normal a vertex looks for the boundary, mm; 0 (default): twice the
  /// largest voxel size.
  vtkSetClampMacro(SearchDistance, double, 0.0, 100.0);
  vtkGetMacro(SearchDistance, double);
  ///@}

  ///@{
  /// Organ-like intensity: within this many standard deviations of the organ's mean (a robust
  /// spread, so organs with darker or brighter patches need more than a Gaussian's 2). Default 3.5.
  vtkSetClampMacro(IntensityTolerance, double, 0.1, 10.0);
  vtkGetMacro(IntensityTolerance, double);
  ///@}

  ///@{
  /// Weight of the smoothness term against the boundary targets. Default 64: the edge voxels are
  /// decided on the CT's values afterwards (the partial-volume boundary), so the membrane can be
  /// stiff, following the organ's shape rather than where the smoothed image's noise crosses the
  /// band; a soft membrane (4) follows that noise and does not settle.
  vtkSetClampMacro(Stiffness, double, 0.0, 1000.0);
  vtkGetMacro(Stiffness, double);
  ///@}

  ///@{
  /// Deformation iterations at most. Default 60 (a stiff membrane settles in about 40–55).
  vtkSetClampMacro(MaximumIterations, int, 0, 10000);
  vtkGetMacro(MaximumIterations, int);
  ///@}

  ///@{
  /// After an update: iterations run, vertex moves held back to avoid a flip, steps halved to
  /// avoid a self-intersection, the organ's intensity model (HU) and the segmented volume (ml).
  vtkGetMacro(Iterations, int);
  vtkGetMacro(AvoidedFlips, vtkIdType);
  vtkGetMacro(AvoidedIntersections, int);
  vtkGetMacro(OrganMean, double);
  vtkGetMacro(OrganStandardDeviation, double);
  ///@}

protected:
  vtkRAFlippingFreeDeformationSegmentation();
  ~vtkRAFlippingFreeDeformationSegmentation() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double TargetEdgeLength = 0;
  double SearchDistance = 0;
  double IntensityTolerance = 3.5;
  double Stiffness = 64.0;
  int MaximumIterations = 60;

  int Iterations = 0;
  vtkIdType AvoidedFlips = 0;
  int AvoidedIntersections = 0;
  double OrganMean = 0;
  double OrganStandardDeviation = 0;

private:
  vtkRAFlippingFreeDeformationSegmentation(
    const vtkRAFlippingFreeDeformationSegmentation&) = delete;
  void operator=(const vtkRAFlippingFreeDeformationSegmentation&) = delete;
};

#endif

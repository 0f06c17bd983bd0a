/**
 * \class vtkRAPropagationLearningSegmentation
 * \brief Slice-by-slice organ segmentation by voxel classification with support vector machines
 * and propagation learning (paper §3, first method; §7 uses it for gallbladders).
 *
 * On the seed's slice the organ's region comes from the initial segmentation (input 1, usually a
 * vtkRAMixtureOfGaussiansSegmentation): its part that holds the seed. An SVM (OpenCV, RBF kernel)
 * is trained on per-voxel features — smoothed intensity, local mean and standard deviation,
 * gradient magnitude, each scaled by the organ's intensity spread — with positives inside the
 * region and negatives in a band outside it. Every other slice is then processed outward from the
 * seed, both ways: the previous slice's region is projected onto it as its region of interest;
 * positives are sampled inside the projection shrunk by MaximumBoundaryShift and negatives in a
 * band outside the projection grown by it (the sampling zone), added to the previous slice's own
 * samples (its region, and a band as far outside it), and a new SVM is trained. The voxels of the
 * grown projection are classified; an opening, the parts that overlap the projection, a closing
 * and hole filling give the slice's region, less the parts the seed slice's SVM mostly rejects
 * (MinimumSeedAgreement): each slice's SVM learns from the one before, so without this anchor a
 * region can drift, slice by slice, into a neighbour that looks like the organ's edge. The regions,
 * with the voxels the organ half fills at their edge, are finally smoothed across slices
 * (SmoothAcrossSlices).
 *
 * Stopping rule: propagation stops in a direction at the first slice whose region is smaller
 * than MinimumSliceArea (mm²) — the organ has ended — and that slice is left empty.
 * MaximumBoundaryShift bounds how far the boundary may move between slices, so a region cannot
 * leak into a neighbouring organ faster than the organ's own wall can slope.
 *
 * Edited slices (input 2, optional): closed planar contours in patient mm, as
 * vtkRALabelMapToContours or the contour editor writes them. Every slice they lie on takes the
 * contours' interior as its region, unchanged, and propagation restarts from it, so a correction
 * flows into the slices beyond it.
 *
 * Output 0: a uint8 label map on the CT's grid (1 = organ). Output 1: its planar contours
 * (vtkRALabelMapToContours). The CT must be in HU; slices are the image's k planes.
 */
#ifndef vtkRAPropagationLearningSegmentation_h
#define vtkRAPropagationLearningSegmentation_h

#include "RapidAnatomyFiltersSegmentationModule.h"
#include "vtkRAOrganSegmentation.h"

class vtkPolyData;
class vtkRAOrganPreset;

class RAPIDANATOMYFILTERSSEGMENTATION_EXPORT vtkRAPropagationLearningSegmentation
  : public vtkRAOrganSegmentation
{
public:
  static vtkRAPropagationLearningSegmentation* New();
  vtkTypeMacro(vtkRAPropagationLearningSegmentation, vtkRAOrganSegmentation);
  void PrintSelf(ostream& os, vtkIndent indent) override;
  // SmoothingSigma (vtkRAOrganSegmentation): In-plane smoothing before the features are computed;
  // default 1 mm here.

  /// The initial segmentation (input 1), whose seed slice starts the propagation.
  void SetInitialSegmentationConnection(vtkAlgorithmOutput* output);
  void SetInitialSegmentationData(vtkImageData* labels);
  /// Edited contours (input 2, optional).
  void SetEditedContoursConnection(vtkAlgorithmOutput* output);
  void SetEditedContoursData(vtkPolyData* contours);

  ///@{
  /// A point inside the organ, patient LPS mm: its slice starts the propagation.
  vtkSetVector3Macro(SeedPoint, double);
  vtkGetVector3Macro(SeedPoint, double);
  ///@}

  ///@{
  /// How far the organ's boundary may move from one slice to the next, mm; 0 (default): the
  /// slice spacing times the tangent of MaximumWallTilt.
  vtkSetClampMacro(MaximumBoundaryShift, double, 0.0, 1000.0);
  vtkGetMacro(MaximumBoundaryShift, double);
  ///@}

  ///@{
  /// How far from the scan axis the organ's walls may lean, degrees, when MaximumBoundaryShift
  /// is 0. Default 60; SetPreset takes the preset's (the liver's is 80: its dome leans further
  /// than 60 degrees, and a smaller bound stops the propagation short of its upper slices).
  vtkSetClampMacro(MaximumWallTilt, double, 1.0, 89.0);
  vtkGetMacro(MaximumWallTilt, double);
  ///@}

  ///@{
  /// A slice whose region is smaller than this (mm²) ends the organ. Default 20.
  vtkSetClampMacro(MinimumSliceArea, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(MinimumSliceArea, double);
  ///@}

  ///@{
  /// Training samples per class and slice (drawn evenly). Default 400.
  vtkSetClampMacro(MaximumSamplesPerClass, int, 10, 100000);
  vtkGetMacro(MaximumSamplesPerClass, int);
  ///@}

  ///@{
  /// SVM parameters: C and the RBF kernel's gamma (features are in units of the organ's
  /// intensity spread). Defaults 2 and 0.5.
  vtkSetClampMacro(SVMC, double, 1e-6, 1e6);
  vtkGetMacro(SVMC, double);
  vtkSetClampMacro(SVMGamma, double, 1e-6, 1e6);
  vtkGetMacro(SVMGamma, double);
  ///@}

  ///@{
  /// Smooth the label map by a Gaussian one voxel wide along each axis, kept where at least half
  /// in (ra::seg::SmoothByOneVoxel), after propagation: each slice is decided on its own, so its
  /// boundary jitters from slice to slice. Edited slices stay as drawn. Default on.
  vtkSetMacro(SmoothAcrossSlices, bool);
  vtkGetMacro(SmoothAcrossSlices, bool);
  vtkBooleanMacro(SmoothAcrossSlices, bool);
  ///@}

  ///@{
  /// A part of a slice's region is kept only if the seed slice's SVM takes at least this fraction
  /// of its voxels for organ; 0 keeps every part. Default 0.5: a part the seed slice's
  /// classifier mostly rejects is a neighbour of like intensity (a muscle, a vessel) that the
  /// propagation would otherwise follow past the organ's end.
  vtkSetClampMacro(MinimumSeedAgreement, double, 0.0, 1.0);
  vtkGetMacro(MinimumSeedAgreement, double);
  ///@}

  void SetPreset(vtkRAOrganPreset* preset) override;

  ///@{
  /// After an update: the first and last slice with organ, how many slices were classified and
  /// how many came from edits, and the segmented volume (ml).
  vtkGetMacro(FirstSlice, int);
  vtkGetMacro(LastSlice, int);
  vtkGetMacro(ClassifiedSlices, int);
  vtkGetMacro(EditedSlices, int);
  ///@}

protected:
  vtkRAPropagationLearningSegmentation();
  ~vtkRAPropagationLearningSegmentation() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double SeedPoint[3] = { 0, 0, 0 };
  double MaximumBoundaryShift = 0;
  double MaximumWallTilt = 60;
  double MinimumSliceArea = 20;
  double MinimumSeedAgreement = 0.5;
  int MaximumSamplesPerClass = 400;
  double SVMC = 2;
  double SVMGamma = 0.5;
  bool SmoothAcrossSlices = true;

  int FirstSlice = -1;
  int LastSlice = -1;
  int ClassifiedSlices = 0;
  int EditedSlices = 0;

private:
  vtkRAPropagationLearningSegmentation(const vtkRAPropagationLearningSegmentation&) = delete;
  void operator=(const vtkRAPropagationLearningSegmentation&) = delete;
};

#endif

/**
 * \class vtkRAOrganSegmentation
 * \brief What the segmentation filters share: a CT in, a label map of the organ (1) out, the
 * organ's intensity window, the smoothing, an organ preset, and the segmented volume.
 *
 * Input 0 is the CT (HU); output 0 an unsigned-char label map on the CT's grid (further
 * outputs are vtkPolyData). Subclasses
 * decide the rest (more inputs and outputs, their own properties); each sets its own default
 * SmoothingSigma.
 */
#ifndef vtkRAOrganSegmentation_h
#define vtkRAOrganSegmentation_h

#include "RapidAnatomyFiltersSegmentationModule.h"
#include "vtkImageAlgorithm.h"

class vtkRAOrganPreset;

class RAPIDANATOMYFILTERSSEGMENTATION_EXPORT vtkRAOrganSegmentation : public vtkImageAlgorithm
{
public:
  vtkAbstractTypeMacro(vtkRAOrganSegmentation, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The organ's intensity window, HU: voxels outside it are never organ. Defaults -60, 250 (a
  /// soft-tissue window).
  vtkSetMacro(LowerIntensity, double);
  vtkGetMacro(LowerIntensity, double);
  vtkSetMacro(UpperIntensity, double);
  vtkGetMacro(UpperIntensity, double);
  ///@}

  ///@{
  /// Gaussian smoothing of the CT before anything else, mm (in-plane only where a subclass
  /// says so).
  vtkSetClampMacro(SmoothingSigma, double, 0.0, 20.0);
  vtkGetMacro(SmoothingSigma, double);
  ///@}

  /// Takes the preset's window and smoothing; subclasses take what else of it they use.
  virtual void SetPreset(vtkRAOrganPreset* preset);

  /// The organ's volume in the last output, ml.
  vtkGetMacro(SegmentedVolume, double);

protected:
  vtkRAOrganSegmentation() = default;
  ~vtkRAOrganSegmentation() override = default;

  /// Every input is an image (a subclass says where one is not).
  int FillInputPortInformation(int port, vtkInformation* info) override;
  /// Output 0 is a label map of unsigned chars; outputs after it, where a subclass has them,
  /// are surfaces or contours (vtkPolyData).
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double LowerIntensity = -60;
  double UpperIntensity = 250;
  double SmoothingSigma = 1.0;
  double SegmentedVolume = 0;

private:
  vtkRAOrganSegmentation(const vtkRAOrganSegmentation&) = delete;
  void operator=(const vtkRAOrganSegmentation&) = delete;
};

#endif

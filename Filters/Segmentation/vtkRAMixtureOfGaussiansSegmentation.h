/**
 * \class vtkRAMixtureOfGaussiansSegmentation
 * \brief Initial organ segmentation from one seed point by a mixture of Gaussians over the CT's
 * intensities (paper §3 and §7: the start of the liver's mesh deformation; also the first slice's
 * region of the propagation learning).
 *
 * The CT is smoothed (SmoothingSigma, mm; on a grid coarsened toward voxels of SmoothingSigma by
 * block means, as the smoothed image holds nothing finer, and the mask refined back to the CT's
 * grid at the end) and a mixture of NumberOfComponents Gaussians is fitted,
 * by expectation-maximisation, to the intensities within SamplingRadius of the seed (those within
 * the organ's intensity window widened by its own width, so air and bone do not take components).
 * The organ is the component most probable at the seed's intensity. Voxels where that
 * component's posterior is at least MinimumPosterior and whose intensity lies in
 * [LowerIntensity, UpperIntensity] are kept; an opening by a ball of OpeningRadius mm cuts the
 * thin bridges to touching organs of similar density, the connected part that holds the seed is
 * kept, a closing by ClosingRadius mm and hole filling restore vessels and the boundary. The
 * mixture is then fitted again around the centre of that result (its voxel nearest its
 * centroid), and the organ segmented again, until the organ's component takes the same
 * intensities as the round before (at most four rounds): wherever the seed lies in the organ,
 * the model and the result are the ones fitted around the organ's middle.
 *
 * Input: a CT in Hounsfield units (any scalar type, any direction matrix). Output: a uint8 label
 * map on the same grid (1 = organ). The seed is in patient (LPS) mm. Errors: a seed outside the
 * volume, a seed whose intensity is outside the window (air, fat or bone), a single-slice volume,
 * an image without air (not a CT: an MR image), non-positive spacing. The properties
 * are usually filled from a vtkRAOrganPreset.
 */
#ifndef vtkRAMixtureOfGaussiansSegmentation_h
#define vtkRAMixtureOfGaussiansSegmentation_h

#include "RapidAnatomyFiltersSegmentationModule.h"
#include "vtkRAOrganSegmentation.h"

class vtkRAOrganPreset;

class RAPIDANATOMYFILTERSSEGMENTATION_EXPORT vtkRAMixtureOfGaussiansSegmentation
  : public vtkRAOrganSegmentation
{
public:
  static vtkRAMixtureOfGaussiansSegmentation* New();
  vtkTypeMacro(vtkRAMixtureOfGaussiansSegmentation, vtkRAOrganSegmentation);
  void PrintSelf(ostream& os, vtkIndent indent) override;
  // SmoothingSigma (vtkRAOrganSegmentation): Gaussian smoothing of the CT before anything else;
  // default 1.5 mm here.

  ///@{
  /// A point inside the organ, patient LPS mm.
  vtkSetVector3Macro(SeedPoint, double);
  vtkGetVector3Macro(SeedPoint, double);
  ///@}

  ///@{
  /// Radius of the ball around the seed whose intensities the mixture is fitted to, mm.
  /// Default 50.
  vtkSetClampMacro(SamplingRadius, double, 1.0, 1000.0);
  vtkGetMacro(SamplingRadius, double);
  ///@}

  ///@{
  /// Gaussians in the mixture. Default 3 (darker tissue, the organ, brighter tissue).
  vtkSetClampMacro(NumberOfComponents, int, 2, 8);
  vtkGetMacro(NumberOfComponents, int);
  ///@}

  ///@{
  /// Smallest posterior of the organ's component for a voxel to count as organ. Default 0.5.
  vtkSetClampMacro(MinimumPosterior, double, 0.0, 1.0);
  vtkGetMacro(MinimumPosterior, double);
  ///@}

  ///@{
  /// Morphological opening and closing radii, mm. Defaults 4 and 4.
  vtkSetClampMacro(OpeningRadius, double, 0.0, 100.0);
  vtkGetMacro(OpeningRadius, double);
  vtkSetClampMacro(ClosingRadius, double, 0.0, 100.0);
  vtkGetMacro(ClosingRadius, double);
  ///@}

  ///@{
  /// The organ's largest plausible volume, ml. While the part that holds the seed is larger, the
  /// opening radius grows (up to three times OpeningRadius) to cut it from what it leaked into.
  /// Default 5000.
  vtkSetClampMacro(MaximumVolume, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(MaximumVolume, double);
  ///@}

  void SetPreset(vtkRAOrganPreset* preset) override;

  ///@{
  /// After an update: the organ component's mean and standard deviation (HU), the seed's
  /// smoothed intensity, the segmented volume (ml) and the opening radius used (mm).
  vtkGetMacro(OrganMean, double);
  vtkGetMacro(OrganStandardDeviation, double);
  vtkGetMacro(SeedIntensity, double);
  vtkGetMacro(UsedOpeningRadius, double);
  ///@}

protected:
  vtkRAMixtureOfGaussiansSegmentation();
  ~vtkRAMixtureOfGaussiansSegmentation() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double SeedPoint[3] = { 0, 0, 0 };
  double SamplingRadius = 50;
  int NumberOfComponents = 3;
  double MinimumPosterior = 0.5;
  double OpeningRadius = 4;
  double ClosingRadius = 4;
  double MaximumVolume = 5000;

  double OrganMean = 0;
  double OrganStandardDeviation = 0;
  double SeedIntensity = 0;
  double UsedOpeningRadius = 0;

private:
  vtkRAMixtureOfGaussiansSegmentation(const vtkRAMixtureOfGaussiansSegmentation&) = delete;
  void operator=(const vtkRAMixtureOfGaussiansSegmentation&) = delete;
};

#endif

/**
 * \class vtkRAAbdominalPhantomSource
 * \brief A synthetic abdominal CT (output 0, Hounsfield units, int16) and its label map (output 1,
 * uint8): the project's own embedded default input, deterministic for a given Seed.
 *
 * The paper's cases are a liver and a gallbladder "from real clinical CT" (§7). Real scans cannot
 * ship with the project, so the demo, the large-case benchmarks and many tests run on this
 * phantom, whose anatomy is chosen to exercise what real data does to the pipeline:
 * - a liver of two lobes joined smoothly, with the gallbladder tucked under its inferior surface
 *   (the paper's two organs, touching, as in Fig. 6);
 * - kidneys, spleen and aorta around them, lungs over the liver dome, all with typical
 *   portal-venous HU values, inside a body of fat and muscle;
 * - a spine of separate vertebrae (several components along z) whose bone surrounds the spinal
 *   canal (a hole in every slice's contour);
 * - partial-volume voxels on every boundary (occupancy ramps over one voxel) and Gaussian noise.
 *
 * Geometry is in patient LPS millimetres with an identity direction matrix, centred on the origin;
 * the anatomy has a fixed size in millimetres, so changing the sampling (Dimensions, PixelSpacing,
 * NumberOfSlices, SliceSpacing) resamples the same patient.
 */
#ifndef vtkRAAbdominalPhantomSource_h
#define vtkRAAbdominalPhantomSource_h

#include "RapidAnatomyFiltersPhantomModule.h"
#include "vtkImageAlgorithm.h"

class RAPIDANATOMYFILTERSPHANTOM_EXPORT vtkRAAbdominalPhantomSource : public vtkImageAlgorithm
{
public:
  static vtkRAAbdominalPhantomSource* New();
  vtkTypeMacro(vtkRAAbdominalPhantomSource, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Label values of output 1.
  enum Labels
  {
    Background = 0,
    Liver = 1,
    Gallbladder = 2,
    RightKidney = 3,
    LeftKidney = 4,
    Spleen = 5,
    Spine = 6,
    Aorta = 7,
    Lungs = 8,
    NumberOfLabels = 9
  };

  /// Name of a label value ("liver", "gallbladder", ...), or nullptr when out of range.
  static const char* GetLabelName(int label);

  /// A point well inside organ \a label (patient LPS mm, the phantom's frame), where a user
  /// would click to seed a segmentation; false for labels without one (background, lungs, spine,
  /// aorta).
  static bool GetOrganSeedPoint(int label, double seed[3]);

  ///@{
  /// In-plane voxel count (columns, rows). Default 256 x 256.
  vtkSetVector2Macro(Dimensions, int);
  vtkGetVector2Macro(Dimensions, int);
  ///@}

  ///@{
  /// Number of axial slices. Default 60.
  vtkSetClampMacro(NumberOfSlices, int, 2, 4096);
  vtkGetMacro(NumberOfSlices, int);
  ///@}

  ///@{
  /// In-plane pixel size in mm. Default 1.5.
  vtkSetClampMacro(PixelSpacing, double, 0.05, 20.0);
  vtkGetMacro(PixelSpacing, double);
  ///@}

  ///@{
  /// Distance between slices in mm. Default 3.
  vtkSetClampMacro(SliceSpacing, double, 0.05, 20.0);
  vtkGetMacro(SliceSpacing, double);
  ///@}

  ///@{
  /// Standard deviation of the CT noise in HU. Default 12.
  vtkSetClampMacro(NoiseStandardDeviation, double, 0.0, 500.0);
  vtkGetMacro(NoiseStandardDeviation, double);
  ///@}

  ///@{
  /// Seed of the noise generator: the same seed gives the same volume, bit for bit.
  vtkSetMacro(Seed, unsigned int);
  vtkGetMacro(Seed, unsigned int);
  ///@}

protected:
  vtkRAAbdominalPhantomSource();
  ~vtkRAAbdominalPhantomSource() override = default;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Dimensions[2] = { 256, 256 };
  int NumberOfSlices = 60;
  double PixelSpacing = 1.5;
  double SliceSpacing = 3.0;
  double NoiseStandardDeviation = 12.0;
  unsigned int Seed = 1;

private:
  vtkRAAbdominalPhantomSource(const vtkRAAbdominalPhantomSource&) = delete;
  void operator=(const vtkRAAbdominalPhantomSource&) = delete;
};

#endif

// ra-benchmark-segmentation: time and accuracy of the segmentation chains (paper §3) on the
// TotalSegmentator CT, beside what a 3D Slicer user does by hand in the same run (threshold the
// preset's window, keep the part connected to the seed: vtkImageThreshold +
// vtkImageConnectivityFilter). The paper's figures: 14.75 min for a liver, 7 min for a
// gallbladder (Matlab, plus manual fixes).
#include "RABenchmarkInputs.h"
#include "RASegmentationChecks.h"

#include "vtkDataArray.h"
#include "vtkImageConnectivityFilter.h"
#include "vtkImageData.h"
#include "vtkImageThreshold.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkRAAbdominalPhantomSource.h"
#include "vtkRAFlippingFreeDeformationSegmentation.h"
#include "vtkRAMixtureOfGaussiansSegmentation.h"
#include "vtkRAOrganPreset.h"
#include "vtkRAPropagationLearningSegmentation.h"

#include <chrono>
#include <cstdio>
#include <string>

namespace
{
using Clock = std::chrono::steady_clock;

double Seconds(Clock::time_point t0)
{
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

void Row(const char* organ, const char* method, double seconds, double dice)
{
  std::printf("| %-11s | %-44s | %7.2f | %6.3f |\n", organ, method, seconds, dice);
}
/// Both methods and the peer on one organ, one row each.
void RunCase(vtkImageData* ct, vtkImageData* reference, const char* organ, const double seed[3])
{
  vtkNew<vtkRAOrganPreset> preset;
  preset->Load(organ);

  auto t0 = Clock::now();
  vtkNew<vtkRAMixtureOfGaussiansSegmentation> start;
  start->SetInputData(ct);
  start->SetPreset(preset);
  start->SetSeedPoint(seed);
  start->Update();
  const double startSeconds = Seconds(t0);
  Row(organ,
    "ours: mixture-of-Gaussians start",
    startSeconds,
    ratest::Dice(start->GetOutput(), reference));

  t0 = Clock::now();
  vtkNew<vtkRAPropagationLearningSegmentation> propagation;
  propagation->SetInputData(ct);
  propagation->SetInitialSegmentationData(start->GetOutput());
  propagation->SetPreset(preset);
  propagation->SetSeedPoint(seed);
  propagation->Update();
  Row(organ,
    "ours: start + SVM propagation learning",
    startSeconds + Seconds(t0),
    ratest::Dice(propagation->GetOutput(), reference));

  t0 = Clock::now();
  vtkNew<vtkRAFlippingFreeDeformationSegmentation> deformation;
  deformation->SetInputData(ct);
  deformation->SetInitialSegmentationData(start->GetOutput());
  deformation->SetPreset(preset);
  deformation->Update();
  Row(organ,
    "ours: start + flipping-free deformation",
    startSeconds + Seconds(t0),
    ratest::Dice(deformation->GetOutput(), reference));

  // The manual recipe: the preset's window, the part connected to the seed.
  t0 = Clock::now();
  vtkNew<vtkImageThreshold> threshold;
  threshold->SetInputData(ct);
  threshold->ThresholdBetween(preset->GetLowerIntensity(), preset->GetUpperIntensity());
  threshold->SetInValue(1);
  threshold->SetOutValue(0);
  threshold->SetOutputScalarTypeToUnsignedChar();
  vtkNew<vtkImageConnectivityFilter> connected;
  connected->SetInputConnection(threshold->GetOutputPort());
  connected->SetScalarRange(1, 1);
  connected->SetExtractionModeToSeededRegions();
  vtkNew<vtkPolyData> seedData;
  // vtkImageConnectivityFilter takes seeds in the image's (index-aligned) frame.
  double ijk[3], local[3];
  ct->TransformPhysicalPointToContinuousIndex(seed, ijk);
  for (int a = 0; a < 3; ++a)
  {
    local[a] = ct->GetOrigin()[a] + ijk[a] * ct->GetSpacing()[a];
  }
  vtkNew<vtkPoints> localSeed;
  localSeed->InsertNextPoint(local);
  seedData->SetPoints(localSeed);
  connected->SetSeedData(seedData);
  connected->Update();
  Row(organ,
    "peer: window threshold + connected to seed (VTK)",
    Seconds(t0),
    ratest::Dice(connected->GetOutput(), reference));
}
}

int main(int argc, char* argv[])
{
  const std::string data = argc > 1 ? argv[1] : RA_DATA_DIR;
  const std::string dir = data + "/totalseg-abdomen-3mm/";
  auto ct = rabench::ReadImage(dir + "ct.nii.gz");
  if (!ct || !ct->GetPointData()->GetScalars())
  {
    std::fprintf(stderr, "ra-benchmark-segmentation: cannot read %sct.nii.gz\n", dir.c_str());
    return 1;
  }
  struct Case
  {
    const char* Organ;
    double Seed[3]; // LPS mm, near the organ's middle
  };
  const Case cases[] = { { "liver", { -65, -185.3, 391.3 } },
    { "gallbladder", { -65, -210.8, 364.3 } } };
  std::printf(
    "TotalSegmentator abdomen CT, %d x %d x %d voxels of 3 mm; Dice against its masks\n\n",
    ct->GetDimensions()[0],
    ct->GetDimensions()[1],
    ct->GetDimensions()[2]);
  std::printf(
    "| organ       | method                                       | seconds |   Dice |\n");
  std::printf("|---|---|---|---|\n");
  for (const Case& c : cases)
  {
    RunCase(ct, rabench::ReadImage(dir + c.Organ + ".nii.gz"), c.Organ, c.Seed);
  }
  // A clinical-size scan: the phantom at 512 x 512 x 120, 0.75 x 0.75 x 1.5 mm (31 M voxels).
  vtkNew<vtkRAAbdominalPhantomSource> phantom;
  phantom->SetDimensions(512, 512);
  phantom->SetPixelSpacing(0.75);
  phantom->SetSliceSpacing(1.5);
  phantom->SetNumberOfSlices(120);
  phantom->Update();
  auto* big = vtkImageData::SafeDownCast(phantom->GetOutputDataObject(0));
  auto* bigLabels = vtkImageData::SafeDownCast(phantom->GetOutputDataObject(1));
  std::printf(
    "\nPhantom, 512 x 512 x 120 voxels of 0.75 x 0.75 x 1.5 mm; Dice against its labels\n\n");
  std::printf(
    "| organ       | method                                       | seconds |   Dice |\n");
  std::printf("|---|---|---|---|\n");
  for (int label : { vtkRAAbdominalPhantomSource::Liver, vtkRAAbdominalPhantomSource::Gallbladder })
  {
    double seed[3];
    vtkRAAbdominalPhantomSource::GetOrganSeedPoint(label, seed);
    RunCase(big,
      ratest::LabelOnly(bigLabels, label),
      vtkRAAbdominalPhantomSource::GetLabelName(label),
      seed);
  }
  std::printf("\nPaper (Table 1): liver 14.75 min, gallbladder 7 min per organ.\n");
  return 0;
}

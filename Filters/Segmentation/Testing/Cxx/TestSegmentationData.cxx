// Segmentation on a real CT (TotalSegmentator's abdomen at 3 mm) against the model's masks.
#include "RASegmentationChecks.h"
#include "RATestImages.h"
#include "vtkRAMedicalImageWriter.h"

#include "vtkRAMixtureOfGaussiansSegmentation.h"
#include "vtkRAOrganPreset.h"
#include "vtkRAPropagationLearningSegmentation.h"

#include "vtkTimerLog.h"

#include <gtest/gtest.h>

namespace
{
const char* const CT = "totalseg-abdomen-3mm/ct.nii.gz";

struct Case
{
  const char* Organ;
  const char* Mask;
};

vtkSmartPointer<vtkImageData> MixtureStart(vtkImageData* ct,
  const char* organ,
  const std::array<double, 3>& seed)
{
  vtkNew<vtkRAOrganPreset> preset;
  preset->Load(organ);
  vtkNew<vtkRAMixtureOfGaussiansSegmentation> mog;
  mog->SetInputData(ct);
  mog->SetPreset(preset);
  mog->SetSeedPoint(seed.data());
  mog->Update();
  std::cout << organ << ": mixture start " << mog->GetSegmentedVolume() << " ml, organ "
            << mog->GetOrganMean() << " +- " << mog->GetOrganStandardDeviation() << " HU, opening "
            << mog->GetUsedOpeningRadius() << " mm\n";
  return mog->GetOutput();
}
}

TEST(SegmentationData, MixtureOfGaussiansStart)
{
  auto ct = ratest::ReadImage(CT);
  for (const Case c : { Case{ "liver", "totalseg-abdomen-3mm/liver.nii.gz" },
         Case{ "gallbladder", "totalseg-abdomen-3mm/gallbladder.nii.gz" } })
  {
    auto reference = ratest::ReadImage(c.Mask);
    const auto seed = ratest::SeedInside(reference, 0.5);
    auto labels = MixtureStart(ct, c.Organ, seed);
    const double dice = ratest::Dice(labels, reference);
    std::cout << c.Organ << ": mixture start Dice " << dice << "\n";
    EXPECT_GT(dice, 0.7) << c.Organ;
  }
}

TEST(SegmentationData, PropagationLearning)
{
  auto ct = ratest::ReadImage(CT);
  for (const Case c : { Case{ "liver", "totalseg-abdomen-3mm/liver.nii.gz" },
         Case{ "gallbladder", "totalseg-abdomen-3mm/gallbladder.nii.gz" } })
  {
    auto reference = ratest::ReadImage(c.Mask);
    for (double where : { 0.5, 0.3, 0.7 })
    {
      const auto seed = ratest::SeedInside(reference, where);
      vtkNew<vtkTimerLog> timer;
      timer->StartTimer();
      auto start = MixtureStart(ct, c.Organ, seed);
      vtkNew<vtkRAOrganPreset> preset;
      preset->Load(c.Organ);
      vtkNew<vtkRAPropagationLearningSegmentation> propagation;
      propagation->SetInputData(ct);
      propagation->SetInitialSegmentationData(start);
      propagation->SetPreset(preset);
      propagation->SetSeedPoint(seed.data());
      propagation->Update();
      timer->StopTimer();
      const double dice = ratest::Dice(propagation->GetOutput(), reference);
      if (getenv("RA_SAVE"))
      {
        vtkNew<vtkRAMedicalImageWriter> w;
        w->SetInputData(propagation->GetOutput());
        w->SetFileName((std::string("/tmp/scratch/prop_") + c.Organ + ".nii.gz").c_str());
        w->Write();
      }
      std::cout << c.Organ << " seed at " << where << ": propagation Dice " << dice << ", slices "
                << propagation->GetFirstSlice() << "-" << propagation->GetLastSlice() << ", "
                << propagation->GetSegmentedVolume() << " ml, " << timer->GetElapsedTime()
                << " s\n";
    }
  }
}

// Segmentation on a real CT (TotalSegmentator's abdomen at 3 mm, unenhanced) against the model's
// masks: each method from three seeds inside the organ.
#include "RASegmentationChecks.h"
#include "RASegmentationRuns.h"
#include "RATestImages.h"

#include "vtkRAMeshQuality.h"

#include <gtest/gtest.h>

namespace
{
const char* const CT = "totalseg-abdomen-3mm/ct.nii.gz";

struct Case
{
  const char* Organ;
  const char* Method;
  double MinimumDice;      ///< against the reference, from every seed
  double MinimumAgreement; ///< between the results of two seeds
};

void Check(const Case& c)
{
  auto ct = ratest::ReadImage(CT);
  auto reference = ratest::ReadImage(std::string("totalseg-abdomen-3mm/") + c.Organ + ".nii.gz");
  std::vector<vtkSmartPointer<vtkImageData>> results;
  for (double where : { 0.5, 0.3, 0.7 })
  {
    const auto seed = ratest::SeedInside(reference, where);
    const ratest::Segmented s = ratest::Segment(ct, c.Organ, c.Method, seed);
    const double dice = ratest::Dice(s.Labels, reference);
    std::cout << c.Organ << ", " << c.Method << ", seed at " << where << " of its length ("
              << seed[0] << ", " << seed[1] << ", " << seed[2] << "): Dice " << dice
              << " (mixture start " << ratest::Dice(s.Start, reference) << ")\n";
    EXPECT_GE(dice, c.MinimumDice) << c.Organ << " seed " << where;
    if (s.Surface)
    {
      // The deformation's promise: its surface never intersects itself.
      vtkNew<vtkRAMeshQuality> quality;
      quality->SetInputData(s.Surface);
      quality->Update();
      EXPECT_TRUE(quality->GetWatertight());
      EXPECT_TRUE(quality->GetConsistentlyOriented());
      EXPECT_EQ(quality->GetSelfIntersections(), 0);
    }
    results.push_back(s.Labels);
  }
  for (std::size_t a = 0; a < results.size(); ++a)
  {
    for (std::size_t b = a + 1; b < results.size(); ++b)
    {
      const double agreement = ratest::Dice(results[a], results[b]);
      std::cout << c.Organ << ", " << c.Method << ": seeds " << a << " and " << b
                << " agree at Dice " << agreement << "\n";
      EXPECT_GE(agreement, c.MinimumAgreement);
    }
  }
}
}

// The targets are 0.92 for the liver and 0.75 for the gallbladder, and 0.9 between seeds. The
// liver's bounds are the issue's; the gallbladder's is what propagation reaches today on this
// unenhanced CT, held as a regression. History: the
// partial-volume boundary (AddPartialVolumeBoundary) took the liver from 0.886 to 0.903 by
// deformation and from 0.84 to 0.878 by propagation, the gallbladder from 0.757 to 0.808; the
// stiffer deformation took the liver to 0.914-0.917, the liver preset's wall tilt (80 degrees)
// its propagation to 0.884-0.904, with seeds agreeing at 0.95 (the bound keeps the 0.9
// and a margin). Deformation targets at the halfway edge of the blurred step (not where the
// profile leaves the organ's band) took the liver to 0.922, the 0.92. Smoothing the
// propagation's label map across slices took its liver to 0.890-0.909 and its gallbladder to
// 0.828. Sampling the negatives beyond the boundary's possible shift, and keeping only the parts
// the seed slice's classifier mostly accepts, took its liver to 0.921-0.926 (the 0.92)
// and its gallbladder to 0.818 (bound 0.80).
TEST(SegmentationData, LiverByDeformation)
{
  Check({ "liver", "deformation", 0.92, 0.97 });
}

TEST(SegmentationData, LiverByPropagation)
{
  Check({ "liver", "propagation", 0.92, 0.93 });
}

TEST(SegmentationData, GallbladderByPropagation)
{
  Check({ "gallbladder", "propagation", 0.80, 0.9 });
}

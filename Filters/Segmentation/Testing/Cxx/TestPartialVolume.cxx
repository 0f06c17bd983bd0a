// The segmentation module's private partial-volume rule (RAVolume.h), on a synthetic organ.
#include "RAVolume.h"

#include <gtest/gtest.h>

using ra::seg::Grid;
using ra::seg::Mask;
using ra::seg::Scalar;

namespace
{
/// A 20-voxel cube of organ (50 HU) in fat (-100 HU); the mask holds the cube less its outer
/// layer, whose voxels take \a partial (their intensity, as if partly organ) on the +x face and
/// -100 elsewhere.
struct Scene
{
  Grid G{ { 30, 30, 30 }, { 1, 1, 1 } };
  Scalar Image{ G, -100.0f };
  Mask Labels{ G, 0 };
  Scene(float partial)
  {
    for (int k = 5; k < 25; ++k)
      for (int j = 5; j < 25; ++j)
        for (int i = 5; i < 25; ++i)
        {
          const bool layer = i == 5 || i == 24 || j == 5 || j == 24 || k == 5 || k == 24;
          Image(i, j, k) =
            layer ? (i == 24 && j > 5 && j < 24 && k > 5 && k < 24 ? partial : -100.0f) : 50.0f;
          Labels(i, j, k) = layer ? 0 : 1;
        }
  }
};
}

TEST(PartialVolume, AddsTheVoxelsTheOrganMostlyFills)
{
  Scene s(0.0f); // two thirds organ, one third fat
  const std::size_t before = ra::seg::Count(s.Labels);
  ra::seg::AddPartialVolumeBoundary(s.Image, s.Labels, -40.0f, 220.0f);
  // The +x face's 18 x 18 partial voxels join; the fat around the rest does not.
  EXPECT_EQ(ra::seg::Count(s.Labels), before + 18 * 18);
  EXPECT_EQ(s.Labels(24, 10, 10), 1);
  EXPECT_EQ(s.Labels(5, 10, 10), 0);
  EXPECT_EQ(s.Labels(25, 10, 10), 0); // one layer only
}

TEST(PartialVolume, LeavesTheVoxelsTheOrganFillsLessThanHalf)
{
  Scene s(-60.0f); // about a quarter organ
  const std::size_t before = ra::seg::Count(s.Labels);
  ra::seg::AddPartialVolumeBoundary(s.Image, s.Labels, -200.0f, 220.0f);
  EXPECT_EQ(ra::seg::Count(s.Labels), before);
}

TEST(PartialVolume, KeepsToTheIntensityWindow)
{
  Scene s(0.0f);
  const std::size_t before = ra::seg::Count(s.Labels);
  ra::seg::AddPartialVolumeBoundary(s.Image, s.Labels, 10.0f, 220.0f); // 0 HU is outside it
  EXPECT_EQ(ra::seg::Count(s.Labels), before);
}

TEST(PartialVolume, AnEmptyMaskStaysEmpty)
{
  Scene s(0.0f);
  Mask empty(s.G, 0);
  ra::seg::AddPartialVolumeBoundary(s.Image, empty, -1000.0f, 1000.0f);
  EXPECT_EQ(ra::seg::Count(empty), 0u);
}

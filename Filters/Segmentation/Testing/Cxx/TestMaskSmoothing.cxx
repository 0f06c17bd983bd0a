// The segmentation module's private mask smoothing (RAVolume.h): what propagation does to its
// slice-by-slice label map.
#include "RAVolume.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <iostream>

using ra::seg::Grid;
using ra::seg::Mask;

namespace
{
/// A cylinder along k whose disc radius alternates between \a even and \a odd voxels from one
/// slice to the next: the steps a slice-by-slice classification leaves.
Mask JitteredCylinder(const Grid& g, double even, double odd)
{
  Mask m(g, 0);
  const double ci = 0.5 * (g.Dims[0] - 1), cj = 0.5 * (g.Dims[1] - 1);
  for (int k = 4; k < g.Dims[2] - 4; ++k)
  {
    const double r = k % 2 ? odd : even;
    for (int j = 0; j < g.Dims[1]; ++j)
      for (int i = 0; i < g.Dims[0]; ++i)
      {
        m(i, j, k) = (i - ci) * (i - ci) + (j - cj) * (j - cj) <= r * r ? 1 : 0;
      }
  }
  return m;
}

std::size_t SliceCount(const Mask& m, int k)
{
  const auto first = m.V.begin() + m.G.SliceSize() * k;
  return static_cast<std::size_t>(std::count(first, first + m.G.SliceSize(), 1));
}
} // namespace

TEST(MaskSmoothing, EvensOutStepsBetweenSlices)
{
  const Grid g{ { 40, 40, 30 }, { 0.8, 0.8, 3.0 } };
  const Mask jittered = JitteredCylinder(g, 8, 10);
  const Mask smoothed = ra::seg::SmoothByOneVoxel(jittered);
  // In the cylinder's middle, away from its ends, the areas of neighbouring slices.
  long before = 0, after = 0;
  for (int k = 8; k < 22; ++k)
  {
    before = std::max(before,
      std::labs(static_cast<long>(SliceCount(jittered, k)) -
        static_cast<long>(SliceCount(jittered, k + 1))));
    after = std::max(after,
      std::labs(static_cast<long>(SliceCount(smoothed, k)) -
        static_cast<long>(SliceCount(smoothed, k + 1))));
  }
  std::cout << "largest step between slices: " << before << " voxels before, " << after
            << " after\n";
  EXPECT_LT(after, before / 3);
  // The volume stays about that of the mean disc.
  const double ratio =
    static_cast<double>(ra::seg::Count(smoothed)) / static_cast<double>(ra::seg::Count(jittered));
  std::cout << "volume after / before: " << ratio << "\n";
  EXPECT_NEAR(ratio, 1.0, 0.08);
}

TEST(MaskSmoothing, KeepsWhatItWouldErase)
{
  const Grid g{ { 9, 9, 9 }, { 1, 1, 1 } };
  Mask speck(g, 0);
  speck(4, 4, 4) = 1;
  const Mask out = ra::seg::SmoothByOneVoxel(speck);
  EXPECT_EQ(ra::seg::Count(out), 1u);
  EXPECT_EQ(out(4, 4, 4), 1);
}

TEST(MaskSmoothing, AnEmptyMaskStaysEmpty)
{
  const Grid g{ { 9, 9, 9 }, { 1, 1, 1 } };
  EXPECT_EQ(ra::seg::Count(ra::seg::SmoothByOneVoxel(Mask(g, 0))), 0u);
}

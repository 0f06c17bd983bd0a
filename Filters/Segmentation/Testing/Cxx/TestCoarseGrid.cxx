// The segmentation module's private coarse-grid kernel (RAVolume.h): the mixture start works on
// block means of a fine CT and refines its mask back to the CT's grid.
#include "RAVolume.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

using ra::seg::Grid;
using ra::seg::Mask;
using ra::seg::Scalar;

namespace
{
/// A ball of \a radius mm centred \a centre mm from the grid's first voxel centre.
Mask Ball(const Grid& g, const std::array<double, 3>& centre, double radius)
{
  Mask m(g, 0);
  for (int k = 0; k < g.Dims[2]; ++k)
    for (int j = 0; j < g.Dims[1]; ++j)
      for (int i = 0; i < g.Dims[0]; ++i)
      {
        const double d[3] = {
          i * g.Spacing[0] - centre[0], j * g.Spacing[1] - centre[1], k * g.Spacing[2] - centre[2]
        };
        m(i, j, k) = d[0] * d[0] + d[1] * d[1] + d[2] * d[2] <= radius * radius ? 1 : 0;
      }
  return m;
}

double Dice(const Mask& a, const Mask& b)
{
  std::size_t both = 0, sum = 0;
  for (std::size_t n = 0; n < a.V.size(); ++n)
  {
    both += a.V[n] && b.V[n];
    sum += (a.V[n] != 0) + (b.V[n] != 0);
  }
  return 2.0 * both / sum;
}
}

TEST(CoarseGrid, FactorsBringTheVoxelsUpToTheSpacingWithoutPassingIt)
{
  const Grid g{ { 512, 512, 120 }, { 0.75, 0.75, 1.5 } };
  EXPECT_EQ(ra::seg::CoarseningFactors(g, 2.0), (std::array<int, 3>{ 2, 2, 1 }));
  EXPECT_EQ(ra::seg::CoarseningFactors(g, 3.0), (std::array<int, 3>{ 4, 4, 2 }));
  EXPECT_EQ(ra::seg::CoarseningFactors(g, 0.0), (std::array<int, 3>{ 1, 1, 1 }));
  // Never more than an axis has: a single-voxel axis stays one voxel.
  EXPECT_EQ(ra::seg::CoarseningFactors(Grid{ { 40, 40, 1 }, { 1, 1, 1 } }, 5.0),
    (std::array<int, 3>{ 5, 5, 1 }));
}

TEST(CoarseGrid, BlockMeansKeepTheMeanAndCoverPartialBlocks)
{
  const Grid g{ { 7, 5, 3 }, { 1, 1, 2 } };
  Scalar image(g);
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j < 5; ++j)
      for (int i = 0; i < 7; ++i)
      {
        image(i, j, k) = static_cast<float>(i + 10 * j + 100 * k);
      }
  const Scalar coarse = ra::seg::BlockMean(image, { 2, 2, 1 });
  EXPECT_EQ(coarse.G.Dims, (std::array<int, 3>{ 4, 3, 3 }));
  EXPECT_EQ(coarse.G.Spacing, (std::array<double, 3>{ 2, 2, 2 }));
  EXPECT_FLOAT_EQ(coarse(0, 0, 0), 0.5f + 5.0f);           // i 0-1, j 0-1
  EXPECT_FLOAT_EQ(coarse(3, 2, 1), 6.0f + 40.0f + 100.0f); // the corner's one-voxel block
  EXPECT_FLOAT_EQ(coarse(1, 1, 2), 2.5f + 25.0f + 200.0f);
}

TEST(CoarseGrid, RefinedMaskIsTheFineShapeNotAStaircase)
{
  // A 12 mm ball on a 0.75 mm grid, found on the 1.5 mm grid and refined: it overlaps the ball
  // found at full resolution better than the coarse voxels copied would.
  const Grid fine{ { 60, 60, 40 }, { 0.75, 0.75, 0.75 } };
  const std::array<int, 3> factors{ 2, 2, 2 };
  const Grid coarseGrid{ { 30, 30, 20 }, { 1.5, 1.5, 1.5 } };
  // Coarse voxel c's centre sits at fine index 2c + 0.5, 0.375 mm past its first fine voxel.
  const Mask coarse = Ball(coarseGrid, { 22.125 - 0.375, 22.125 - 0.375, 15.0 - 0.375 }, 12);
  const Mask exact = Ball(fine, { 22.125, 22.125, 15.0 }, 12);
  const Mask refined = ra::seg::Refine(coarse, factors, fine);
  Mask copied(fine, 0);
  for (int k = 0; k < fine.Dims[2]; ++k)
    for (int j = 0; j < fine.Dims[1]; ++j)
      for (int i = 0; i < fine.Dims[0]; ++i)
      {
        copied(i, j, k) = coarse(i / 2, j / 2, k / 2);
      }
  std::cout << "refined: Dice " << Dice(refined, exact) << ", copied: " << Dice(copied, exact)
            << "\n";
  EXPECT_GT(Dice(refined, exact), 0.965);                       // 0.970
  EXPECT_GT(Dice(refined, exact), Dice(copied, exact) + 0.005); // 0.960
  // Factors of one give the mask back unchanged.
  EXPECT_EQ(ra::seg::Refine(exact, { 1, 1, 1 }, fine).V, exact.V);
}

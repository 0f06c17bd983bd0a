// Private: the checks every segmentation filter makes on its CT and seed before any work.
#ifndef RASeedCheck_h
#define RASeedCheck_h

#include "RAVolume.h"

#include <string>

class vtkImageData;

namespace ra
{
namespace seg
{
/// Empty when \a ct can be segmented from \a seed (LPS mm), else the problem in words: no
/// scalars, fewer than 2 slices, not Hounsfield units (an MR image), seed outside the volume.
/// \a index receives the seed's voxel.
std::string CheckCTAndSeed(vtkImageData* ct, const double seed[3], Index3& index);

/// Median of \a image over the voxels within \a radius mm of \a index.
float MedianAround(const Scalar& image, const Index3& index, double radius);
} // namespace seg
} // namespace ra

#endif

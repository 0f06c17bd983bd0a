#include "RASeedCheck.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkPointData.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace ra
{
namespace seg
{
std::string CheckCTAndSeed(vtkImageData* ct, const double seed[3], Index3& index)
{
  vtkDataArray* scalars = ct ? ct->GetPointData()->GetScalars() : nullptr;
  if (!scalars || scalars->GetNumberOfTuples() == 0)
  {
    return "the image has no voxel values";
  }
  int dims[3];
  ct->GetDimensions(dims);
  const double* spacing = ct->GetSpacing();
  for (int a = 0; a < 3; ++a)
  {
    if (!(spacing[a] > 0))
    {
      std::ostringstream s;
      s << "the voxel spacing " << spacing[0] << " x " << spacing[1] << " x " << spacing[2]
        << " mm is not positive";
      return s.str();
    }
  }
  if (dims[2] < 2)
  {
    return "the image has a single slice; segmentation needs a volume";
  }
  // Every CT of a body holds air around it (about -1000 HU); MR and other modalities have no
  // negative values. A threshold far above air leaves room for cropped CTs.
  double range[2];
  scalars->GetRange(range, 0);
  if (range[0] > -300)
  {
    std::ostringstream s;
    s << "the image does not look like a CT in Hounsfield units (lowest value " << range[0]
      << ", no air below -300): an MR image? Segmentation presets are in HU";
    return s.str();
  }
  double continuous[3];
  ct->TransformPhysicalPointToContinuousIndex(seed, continuous);
  for (int a = 0; a < 3; ++a)
  {
    index[a] = static_cast<int>(std::lround(continuous[a]));
    if (index[a] < 0 || index[a] >= dims[a])
    {
      double lo[3], hi[3];
      ct->TransformIndexToPhysicalPoint(0, 0, 0, lo);
      ct->TransformIndexToPhysicalPoint(dims[0] - 1, dims[1] - 1, dims[2] - 1, hi);
      std::ostringstream s;
      s << "the seed (" << seed[0] << ", " << seed[1] << ", " << seed[2]
        << ") mm LPS is outside the volume, which runs from (" << lo[0] << ", " << lo[1] << ", "
        << lo[2] << ") to (" << hi[0] << ", " << hi[1] << ", " << hi[2] << ")";
      return s.str();
    }
  }
  return std::string();
}

float MedianAround(const Scalar& image, const Index3& index, double radius)
{
  const Grid& g = image.G;
  std::vector<float> values;
  int reach[3];
  for (int a = 0; a < 3; ++a)
  {
    reach[a] = static_cast<int>(std::floor(radius / g.Spacing[a]));
  }
  for (int k = std::max(0, index[2] - reach[2]); k <= std::min(g.Dims[2] - 1, index[2] + reach[2]);
       ++k)
    for (int j = std::max(0, index[1] - reach[1]);
         j <= std::min(g.Dims[1] - 1, index[1] + reach[1]);
         ++j)
      for (int i = std::max(0, index[0] - reach[0]);
           i <= std::min(g.Dims[0] - 1, index[0] + reach[0]);
           ++i)
      {
        const double dx = (i - index[0]) * g.Spacing[0], dy = (j - index[1]) * g.Spacing[1],
                     dz = (k - index[2]) * g.Spacing[2];
        if (dx * dx + dy * dy + dz * dz <= radius * radius)
        {
          values.push_back(image(i, j, k));
        }
      }
  if (values.empty())
  {
    return image(index[0], index[1], index[2]);
  }
  std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
  return values[values.size() / 2];
}
} // namespace seg
} // namespace ra

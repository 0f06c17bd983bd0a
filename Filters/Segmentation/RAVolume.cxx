#include "RAVolume.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkPointData.h"
#include "vtkUnsignedCharArray.h"

#include <itkImage.h>
#include <itkRecursiveGaussianImageFilter.h>
#include <itkSignedMaurerDistanceMapImageFilter.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <deque>
#include <limits>

namespace ra
{
namespace seg
{
namespace
{
using ItkFloat = itk::Image<float, 3>;
using ItkMask = itk::Image<unsigned char, 3>;

template<class TImage, class T>
typename TImage::Pointer ToItk(const Volume<T>& volume)
{
  auto image = TImage::New();
  typename TImage::RegionType region;
  typename TImage::SizeType size;
  typename TImage::SpacingType spacing;
  for (int a = 0; a < 3; ++a)
  {
    size[a] = volume.G.Dims[a];
    spacing[a] = volume.G.Spacing[a];
  }
  region.SetSize(size);
  image->SetRegions(region);
  image->SetSpacing(spacing);
  image->Allocate();
  std::copy(volume.V.begin(), volume.V.end(), image->GetBufferPointer());
  return image;
}

template<class T, class TImage>
Volume<T> FromItk(TImage* image, const Grid& grid)
{
  Volume<T> volume(grid);
  const auto* buffer = image->GetBufferPointer();
  std::copy(buffer, buffer + grid.Size(), volume.V.begin());
  return volume;
}
} // namespace

Scalar FromImage(vtkImageData* image, const Box* part)
{
  int dims[3];
  image->GetDimensions(dims);
  double spacing[3];
  image->GetSpacing(spacing);
  Box box;
  box.Hi = { dims[0] - 1, dims[1] - 1, dims[2] - 1 };
  if (part)
  {
    box = *part;
  }
  Scalar volume;
  for (int a = 0; a < 3; ++a)
  {
    volume.G.Dims[a] = box.Hi[a] - box.Lo[a] + 1;
    volume.G.Spacing[a] = spacing[a];
  }
  volume.V.resize(volume.G.Size());
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  const int components = scalars->GetNumberOfComponents();
  // Row by row of the box: \a at(n) gives the first component of the image's n-th value.
  auto copy = [&](auto&& at)
  {
    std::size_t out = 0;
    for (int k = box.Lo[2]; k <= box.Hi[2]; ++k)
      for (int j = box.Lo[1]; j <= box.Hi[1]; ++j)
      {
        const vtkIdType first =
          box.Lo[0] + static_cast<vtkIdType>(dims[0]) * (j + static_cast<vtkIdType>(dims[1]) * k);
        for (int i = 0; i < volume.G.Dims[0]; ++i)
        {
          volume.V[out++] = static_cast<float>(at(first + i));
        }
      }
  };
  switch (scalars->GetDataType())
  {
    vtkTemplateMacro({
      const auto* values = static_cast<const VTK_TT*>(scalars->GetVoidPointer(0));
      copy([&](vtkIdType n) { return values[n * components]; });
    });
    default:
      copy([&](vtkIdType n) { return scalars->GetComponent(n, 0); });
  }
  return volume;
}

void ToImage(const Mask& mask, vtkImageData* like, vtkImageData* output)
{
  output->SetDimensions(mask.G.Dims.data());
  output->SetSpacing(mask.G.Spacing.data());
  output->SetOrigin(like->GetOrigin());
  output->SetDirectionMatrix(like->GetDirectionMatrix());
  vtkNew<vtkUnsignedCharArray> values;
  values->SetName("labels");
  values->SetNumberOfValues(static_cast<vtkIdType>(mask.V.size()));
  std::memcpy(values->GetPointer(0), mask.V.data(), mask.V.size());
  output->GetPointData()->SetScalars(values);
}

Scalar Smooth(const Scalar& image, double sigma)
{
  return Smooth(image, { sigma, sigma, sigma });
}

Scalar Smooth(const Scalar& image, const std::array<double, 3>& sigmas)
{
  if (std::all_of(sigmas.begin(), sigmas.end(), [](double s) { return s <= 0; }))
  {
    return image;
  }
  // One recursive (Deriche) pass per axis: the cost does not grow with sigma. Axes whose voxels
  // are larger than 3 sigma are left alone (the filter needs a few voxels per sigma).
  ItkFloat::Pointer current = ToItk<ItkFloat>(image);
  for (unsigned axis = 0; axis < 3; ++axis)
  {
    const double sigma = sigmas[axis];
    if (sigma <= 0 || image.G.Dims[axis] < 4 || image.G.Spacing[axis] > 3.0 * sigma)
    {
      continue;
    }
    using Filter = itk::RecursiveGaussianImageFilter<ItkFloat, ItkFloat>;
    auto filter = Filter::New();
    filter->SetInput(current);
    filter->SetDirection(axis);
    filter->SetSigma(sigma);
    filter->SetOrder(itk::GaussianOrderEnum::ZeroOrder);
    filter->SetNormalizeAcrossScale(false);
    filter->Update();
    current = filter->GetOutput();
    current->DisconnectPipeline();
  }
  return FromItk<float>(current.GetPointer(), image.G);
}

std::array<int, 3> CoarseningFactors(const Grid& g, double spacing)
{
  std::array<int, 3> factors;
  for (int a = 0; a < 3; ++a)
  {
    factors[a] = std::max(1, static_cast<int>(std::floor(spacing / g.Spacing[a] + 1e-9)));
    factors[a] = std::min(factors[a], std::max(1, g.Dims[a]));
  }
  return factors;
}

Scalar BlockMean(const Scalar& image, const std::array<int, 3>& factors)
{
  const Grid& fine = image.G;
  Grid g;
  for (int a = 0; a < 3; ++a)
  {
    g.Dims[a] = (fine.Dims[a] + factors[a] - 1) / factors[a];
    g.Spacing[a] = fine.Spacing[a] * factors[a];
  }
  if (factors == std::array<int, 3>{ 1, 1, 1 })
  {
    return image;
  }
  // Sums in double, one coarse slice at a time: 31 M fine voxels make 4 M coarse ones at most
  // per pass, and no float loses the small differences between neighbours.
  Scalar out(g, 0.0f);
  std::vector<double> sum(g.SliceSize());
  std::vector<int> count(g.SliceSize());
  for (int k = 0; k < g.Dims[2]; ++k)
  {
    std::fill(sum.begin(), sum.end(), 0.0);
    std::fill(count.begin(), count.end(), 0);
    const int kEnd = std::min(fine.Dims[2], (k + 1) * factors[2]);
    for (int fk = k * factors[2]; fk < kEnd; ++fk)
      for (int fj = 0; fj < fine.Dims[1]; ++fj)
      {
        const float* row = &image.V[fine.Offset(0, fj, fk)];
        const std::size_t coarseRow = static_cast<std::size_t>(fj / factors[1]) * g.Dims[0];
        for (int fi = 0; fi < fine.Dims[0]; ++fi)
        {
          sum[coarseRow + fi / factors[0]] += row[fi];
          ++count[coarseRow + fi / factors[0]];
        }
      }
    float* slice = &out.V[g.Offset(0, 0, k)];
    for (std::size_t n = 0; n < sum.size(); ++n)
    {
      slice[n] = static_cast<float>(sum[n] / count[n]);
    }
  }
  return out;
}

Mask Refine(const Mask& coarse, const std::array<int, 3>& factors, const Grid& fine)
{
  const Grid& g = coarse.G;
  Mask out(fine, 0);
  if (factors == std::array<int, 3>{ 1, 1, 1 })
  {
    out.V = coarse.V;
    return out;
  }
  // Per axis, each fine index's two coarse neighbours and the weight of the upper one.
  struct Tap
  {
    int Lo, Hi;
    float W;
  };
  std::array<std::vector<Tap>, 3> taps;
  for (int a = 0; a < 3; ++a)
  {
    taps[a].resize(fine.Dims[a]);
    for (int f = 0; f < fine.Dims[a]; ++f)
    {
      // Coarse voxel c's centre lies at fine index c * factor + (factor - 1) / 2.
      const double u = (f - 0.5 * (factors[a] - 1)) / factors[a];
      const int lo = std::clamp(static_cast<int>(std::floor(u)), 0, g.Dims[a] - 1);
      const int hi = std::min(lo + 1, g.Dims[a] - 1);
      const float w = static_cast<float>(std::clamp(u - lo, 0.0, 1.0));
      taps[a][f] = { lo, hi, hi == lo ? 0.0f : w };
    }
  }
  for (int k = 0; k < fine.Dims[2]; ++k)
  {
    const Tap tk = taps[2][k];
    for (int j = 0; j < fine.Dims[1]; ++j)
    {
      const Tap tj = taps[1][j];
      for (int i = 0; i < fine.Dims[0]; ++i)
      {
        const Tap ti = taps[0][i];
        auto at = [&](int ci, int cj, int ck) { return static_cast<float>(coarse(ci, cj, ck)); };
        auto row = [&](int cj, int ck)
        { return at(ti.Lo, cj, ck) * (1 - ti.W) + at(ti.Hi, cj, ck) * ti.W; };
        auto plane = [&](int ck) { return row(tj.Lo, ck) * (1 - tj.W) + row(tj.Hi, ck) * tj.W; };
        const float v = plane(tk.Lo) * (1 - tk.W) + plane(tk.Hi) * tk.W;
        out(i, j, k) = v >= 0.5f ? 1 : 0;
      }
    }
  }
  return out;
}

Scalar GradientMagnitude(const Scalar& image)
{
  const Grid& g = image.G;
  Scalar out(g, 0.0f);
  for (int k = 0; k < g.Dims[2]; ++k)
  {
    for (int j = 0; j < g.Dims[1]; ++j)
    {
      for (int i = 0; i < g.Dims[0]; ++i)
      {
        const int p[3] = { i, j, k };
        double sum = 0;
        for (int a = 0; a < 3; ++a)
        {
          int lo[3] = { i, j, k }, hi[3] = { i, j, k };
          lo[a] = std::max(0, p[a] - 1);
          hi[a] = std::min(g.Dims[a] - 1, p[a] + 1);
          if (hi[a] == lo[a])
          {
            continue;
          }
          const double d = (image(hi[0], hi[1], hi[2]) - image(lo[0], lo[1], lo[2])) /
            ((hi[a] - lo[a]) * g.Spacing[a]);
          sum += d * d;
        }
        out(i, j, k) = static_cast<float>(std::sqrt(sum));
      }
    }
  }
  return out;
}

Scalar DistanceToMask(const Mask& mask)
{
  const Grid& g = mask.G;
  if (Count(mask) == 0)
  {
    return Scalar(g, std::numeric_limits<float>::max());
  }
  using Filter = itk::SignedMaurerDistanceMapImageFilter<ItkMask, ItkFloat>;
  auto filter = Filter::New();
  filter->SetInput(ToItk<ItkMask>(mask));
  filter->SetBackgroundValue(0);
  filter->SetInsideIsPositive(false);
  filter->SetSquaredDistance(false);
  filter->SetUseImageSpacing(true);
  filter->Update();
  Scalar distance = FromItk<float>(filter->GetOutput(), g);
  for (float& d : distance.V)
  {
    d = std::max(0.0f, d);
  }
  return distance;
}

Mask Dilate(const Mask& mask, double radius)
{
  if (radius <= 0)
  {
    return mask;
  }
  const Scalar distance = DistanceToMask(mask);
  Mask out(mask.G, 0);
  for (std::size_t n = 0; n < out.V.size(); ++n)
  {
    out.V[n] = distance.V[n] <= radius ? 1 : 0;
  }
  return out;
}

Mask Erode(const Mask& mask, double radius)
{
  if (radius <= 0)
  {
    return mask;
  }
  Mask inverse(mask.G, 0);
  for (std::size_t n = 0; n < mask.V.size(); ++n)
  {
    inverse.V[n] = mask.V[n] ? 0 : 1;
  }
  // Outside the volume counts as background, so material touching the border erodes too.
  const Grid& g = mask.G;
  Mask padded = inverse;
  if (Count(inverse) == 0)
  {
    // No background voxel at all: only the volume's border erodes it.
    for (int k = 0; k < g.Dims[2]; ++k)
      for (int j = 0; j < g.Dims[1]; ++j)
        for (int i = 0; i < g.Dims[0]; ++i)
        {
          const bool border = i == 0 || j == 0 || k == 0 || i == g.Dims[0] - 1 ||
            j == g.Dims[1] - 1 || k == g.Dims[2] - 1;
          padded(i, j, k) = border ? 1 : 0;
        }
  }
  const Scalar distance = DistanceToMask(padded);
  Mask out(g, 0);
  for (std::size_t n = 0; n < out.V.size(); ++n)
  {
    out.V[n] = mask.V[n] && distance.V[n] > radius ? 1 : 0;
  }
  return out;
}

namespace
{
template<class Visit>
void ForNeighbours6(const Grid& g, int i, int j, int k, Visit&& visit)
{
  if (i > 0)
    visit(i - 1, j, k);
  if (i + 1 < g.Dims[0])
    visit(i + 1, j, k);
  if (j > 0)
    visit(i, j - 1, k);
  if (j + 1 < g.Dims[1])
    visit(i, j + 1, k);
  if (k > 0)
    visit(i, j, k - 1);
  if (k + 1 < g.Dims[2])
    visit(i, j, k + 1);
}

/// Spreads a 6-connected region from the voxels on \a stack: \a take(i, j, k) marks a
/// neighbour and says whether it joined (then it spreads too).
template<class Take>
void Flood6(const Grid& g, std::vector<Index3>& stack, Take&& take)
{
  while (!stack.empty())
  {
    const Index3 p = stack.back();
    stack.pop_back();
    ForNeighbours6(g,
      p[0],
      p[1],
      p[2],
      [&](int i, int j, int k)
      {
        if (take(i, j, k))
        {
          stack.push_back({ i, j, k });
        }
      });
  }
}
} // namespace

Mask ComponentAt(const Mask& mask, const Index3& seed, double searchRadius)
{
  const Grid& g = mask.G;
  Mask out(g, 0);
  if (!g.Contains(seed))
  {
    return out;
  }
  Index3 start = seed;
  if (!mask(seed[0], seed[1], seed[2]))
  {
    // The nearest material voxel within the search radius.
    double best = searchRadius * searchRadius;
    bool found = false;
    int reach[3];
    for (int a = 0; a < 3; ++a)
    {
      reach[a] = static_cast<int>(std::ceil(searchRadius / g.Spacing[a]));
    }
    for (int k = std::max(0, seed[2] - reach[2]); k <= std::min(g.Dims[2] - 1, seed[2] + reach[2]);
         ++k)
      for (int j = std::max(0, seed[1] - reach[1]);
           j <= std::min(g.Dims[1] - 1, seed[1] + reach[1]);
           ++j)
        for (int i = std::max(0, seed[0] - reach[0]);
             i <= std::min(g.Dims[0] - 1, seed[0] + reach[0]);
             ++i)
        {
          if (!mask(i, j, k))
          {
            continue;
          }
          const double dx = (i - seed[0]) * g.Spacing[0], dy = (j - seed[1]) * g.Spacing[1],
                       dz = (k - seed[2]) * g.Spacing[2];
          const double d2 = dx * dx + dy * dy + dz * dz;
          if (d2 <= best)
          {
            best = d2;
            start = { i, j, k };
            found = true;
          }
        }
    if (!found)
    {
      return out;
    }
  }
  std::vector<Index3> stack{ start };
  out(start[0], start[1], start[2]) = 1;
  Flood6(g,
    stack,
    [&](int i, int j, int k)
    {
      if (!mask(i, j, k) || out(i, j, k))
      {
        return false;
      }
      out(i, j, k) = 1;
      return true;
    });
  return out;
}

Mask SmoothByOneVoxel(const Mask& mask)
{
  const Grid& g = mask.G;
  const double widest = *std::max_element(g.Spacing.begin(), g.Spacing.end());
  // The Gaussian reaches about three sigmas: a crop four voxels wider holds all it changes.
  const Box box = Grown(BoundingBox(mask), 4 * widest, g);
  if (box.Empty())
  {
    return mask;
  }
  const Mask part = Crop(mask, box);
  Scalar values(part.G);
  std::copy(part.V.begin(), part.V.end(), values.V.begin());
  values = Smooth(values, { g.Spacing[0], g.Spacing[1], g.Spacing[2] });
  Mask smoothed(part.G, 0);
  for (std::size_t n = 0; n < values.V.size(); ++n)
  {
    smoothed.V[n] = values.V[n] >= 0.5f ? 1 : 0;
  }
  if (Count(smoothed) == 0)
  {
    return mask;
  }
  Mask out(g, 0);
  Paste(smoothed, box, out);
  return out;
}

Mask OpenByOneVoxel(const Mask& mask)
{
  const Grid& g = mask.G;
  // Erosion: a voxel stays when its six neighbours are all in (outside the volume counts as out).
  Mask eroded(g, 0);
  for (int k = 0; k < g.Dims[2]; ++k)
    for (int j = 0; j < g.Dims[1]; ++j)
      for (int i = 0; i < g.Dims[0]; ++i)
      {
        if (!mask(i, j, k) || i == 0 || j == 0 || k == 0 || i == g.Dims[0] - 1 ||
          j == g.Dims[1] - 1 || k == g.Dims[2] - 1)
        {
          continue;
        }
        eroded(i, j, k) = mask(i - 1, j, k) && mask(i + 1, j, k) && mask(i, j - 1, k) &&
            mask(i, j + 1, k) && mask(i, j, k - 1) && mask(i, j, k + 1)
          ? 1
          : 0;
      }
  // Dilation by the same cross, kept inside the original mask.
  Mask out(g, 0);
  for (int k = 0; k < g.Dims[2]; ++k)
    for (int j = 0; j < g.Dims[1]; ++j)
      for (int i = 0; i < g.Dims[0]; ++i)
      {
        if (!mask(i, j, k))
        {
          continue;
        }
        bool reached = eroded(i, j, k) != 0;
        ForNeighbours6(
          g, i, j, k, [&](int a, int b, int c) { reached = reached || eroded(a, b, c); });
        out(i, j, k) = reached ? 1 : 0;
      }
  return out;
}

Mask LargestComponent(const Mask& mask)
{
  const Grid& g = mask.G;
  std::vector<std::uint32_t> label(g.Size(), 0);
  std::vector<std::size_t> sizes{ 0 };
  std::vector<Index3> stack;
  for (int k = 0; k < g.Dims[2]; ++k)
    for (int j = 0; j < g.Dims[1]; ++j)
      for (int i = 0; i < g.Dims[0]; ++i)
      {
        if (!mask(i, j, k) || label[g.Offset(i, j, k)])
        {
          continue;
        }
        const auto current = static_cast<std::uint32_t>(sizes.size());
        sizes.push_back(1);
        label[g.Offset(i, j, k)] = current;
        stack.push_back({ i, j, k });
        Flood6(g,
          stack,
          [&](int a, int b, int c)
          {
            const std::size_t o = g.Offset(a, b, c);
            if (!mask.V[o] || label[o])
            {
              return false;
            }
            label[o] = current;
            ++sizes[current];
            return true;
          });
      }
  Mask out(g, 0);
  const auto largest =
    static_cast<std::uint32_t>(std::max_element(sizes.begin(), sizes.end()) - sizes.begin());
  for (std::size_t n = 0; largest > 0 && n < out.V.size(); ++n)
  {
    out.V[n] = label[n] == largest ? 1 : 0;
  }
  return out;
}

Mask FillHoles(const Mask& mask)
{
  const Grid& g = mask.G;
  // 3-D: background reachable from the border stays background.
  Mask outside(g, 0);
  std::vector<Index3> stack;
  auto seedOutside = [&](int i, int j, int k)
  {
    if (!mask(i, j, k) && !outside(i, j, k))
    {
      outside(i, j, k) = 1;
      stack.push_back({ i, j, k });
    }
  };
  for (int k = 0; k < g.Dims[2]; ++k)
    for (int j = 0; j < g.Dims[1]; ++j)
      for (int i = 0; i < g.Dims[0]; ++i)
      {
        if (i == 0 || j == 0 || k == 0 || i == g.Dims[0] - 1 || j == g.Dims[1] - 1 ||
          k == g.Dims[2] - 1)
        {
          seedOutside(i, j, k);
        }
      }
  Flood6(g,
    stack,
    [&](int i, int j, int k)
    {
      if (mask(i, j, k) || outside(i, j, k))
      {
        return false;
      }
      outside(i, j, k) = 1;
      return true;
    });
  Mask out(g, 0);
  for (std::size_t n = 0; n < out.V.size(); ++n)
  {
    out.V[n] = outside.V[n] ? 0 : 1;
  }
  // 2-D, per axial slice: a hole open only across slices (a vessel entering the organ) is still
  // a hole in the slice's contour.
  Mask slice2(g, 0);
  for (int k = 0; k < g.Dims[2]; ++k)
  {
    std::vector<std::array<int, 2>> queue;
    auto visit = [&](int i, int j)
    {
      if (!out(i, j, k) && !slice2(i, j, k))
      {
        slice2(i, j, k) = 1;
        queue.push_back({ i, j });
      }
    };
    for (int i = 0; i < g.Dims[0]; ++i)
    {
      visit(i, 0);
      visit(i, g.Dims[1] - 1);
    }
    for (int j = 0; j < g.Dims[1]; ++j)
    {
      visit(0, j);
      visit(g.Dims[0] - 1, j);
    }
    while (!queue.empty())
    {
      const auto p = queue.back();
      queue.pop_back();
      if (p[0] > 0)
        visit(p[0] - 1, p[1]);
      if (p[0] + 1 < g.Dims[0])
        visit(p[0] + 1, p[1]);
      if (p[1] > 0)
        visit(p[0], p[1] - 1);
      if (p[1] + 1 < g.Dims[1])
        visit(p[0], p[1] + 1);
    }
    for (int j = 0; j < g.Dims[1]; ++j)
      for (int i = 0; i < g.Dims[0]; ++i)
        if (!slice2(i, j, k))
          out(i, j, k) = 1;
  }
  return out;
}

Box BoundingBox(const Mask& mask)
{
  const Grid& g = mask.G;
  Box box;
  box.Lo = { g.Dims[0], g.Dims[1], g.Dims[2] };
  box.Hi = { -1, -1, -1 };
  for (int k = 0; k < g.Dims[2]; ++k)
    for (int j = 0; j < g.Dims[1]; ++j)
      for (int i = 0; i < g.Dims[0]; ++i)
      {
        if (mask(i, j, k))
        {
          const int p[3] = { i, j, k };
          for (int a = 0; a < 3; ++a)
          {
            box.Lo[a] = std::min(box.Lo[a], p[a]);
            box.Hi[a] = std::max(box.Hi[a], p[a]);
          }
        }
      }
  return box;
}

Box Grown(const Box& box, double margin, const Grid& grid)
{
  Box out = box;
  if (box.Empty())
  {
    return out;
  }
  for (int a = 0; a < 3; ++a)
  {
    const int reach = static_cast<int>(std::ceil(margin / grid.Spacing[a]));
    out.Lo[a] = std::max(0, box.Lo[a] - reach);
    out.Hi[a] = std::min(grid.Dims[a] - 1, box.Hi[a] + reach);
  }
  return out;
}

std::size_t Count(const Mask& mask)
{
  return static_cast<std::size_t>(
    std::count_if(mask.V.begin(), mask.V.end(), [](std::uint8_t v) { return v != 0; }));
}

void AddPartialVolumeBoundary(vtkImageData* image, Mask& mask, float lower, float upper)
{
  // Only the mask's box, two voxels wider in-plane (where the rule looks), is read and decided.
  Box box = BoundingBox(mask);
  if (box.Empty())
  {
    return;
  }
  for (int a = 0; a < 2; ++a)
  {
    box.Lo[a] = std::max(0, box.Lo[a] - 2);
    box.Hi[a] = std::min(mask.G.Dims[a] - 1, box.Hi[a] + 2);
  }
  Mask part = Crop(mask, box);
  AddPartialVolumeBoundary(FromImage(image, &box), part, lower, upper);
  Paste(part, box, mask);
}

void AddPartialVolumeBoundary(const Scalar& image, Mask& mask, float lower, float upper)
{
  const Grid& g = mask.G;
  const Box box = BoundingBox(mask);
  if (box.Empty())
  {
    return;
  }
  // Two voxels around the mask, in its slices, hold every candidate and the layer beyond it.
  Index3 lo, hi;
  for (int a = 0; a < 3; ++a)
  {
    const int margin = a < 2 ? 2 : 0;
    lo[a] = std::max(0, box.Lo[a] - margin);
    hi[a] = std::min(g.Dims[a] - 1, box.Hi[a] + margin);
  }
  auto forEachVoxel = [&](auto&& f)
  {
    for (int k = lo[2]; k <= hi[2]; ++k)
      for (int j = lo[1]; j <= hi[1]; ++j)
        for (int i = lo[0]; i <= hi[0]; ++i)
        {
          f(i, j, k, g.Offset(i, j, k));
        }
  };
  auto anyInSliceNeighbour = [&](int i, int j, int k, auto&& test)
  {
    const int at[3] = { i, j, k };
    for (int a = 0; a < 2; ++a)
    {
      for (int d : { -1, 1 })
      {
        int n[3] = { at[0], at[1], at[2] };
        n[a] += d;
        if (n[a] >= 0 && n[a] < g.Dims[a] && test(g.Offset(n[0], n[1], n[2])))
        {
          return true;
        }
      }
    }
    return false;
  };
  // The mask's boundary voxels, the candidates just outside it, and the layer beyond those.
  enum : std::uint8_t
  {
    Edge = 1,
    Candidate = 2,
    Beyond = 4
  };
  std::vector<std::uint8_t> role(g.Size(), 0);
  forEachVoxel(
    [&](int i, int j, int k, std::size_t o)
    {
      const bool in = mask.V[o] != 0;
      if (anyInSliceNeighbour(i, j, k, [&](std::size_t n) { return (mask.V[n] != 0) != in; }))
      {
        role[o] = in ? Edge : Candidate;
      }
    });
  forEachVoxel(
    [&](int i, int j, int k, std::size_t o)
    {
      if (!mask.V[o] && role[o] == 0 &&
        anyInSliceNeighbour(i, j, k, [&](std::size_t n) { return role[n] == Candidate; }))
      {
        role[o] = Beyond;
      }
    });
  std::vector<std::size_t> added;
  forEachVoxel(
    [&](int i, int j, int k, std::size_t o)
    {
      const float value = image.V[o];
      if (role[o] != Candidate || value < lower || value > upper)
      {
        return;
      }
      double organ = 0, around = 0;
      int organCount = 0, aroundCount = 0;
      for (int dj = -1; dj <= 1; ++dj)
      {
        for (int di = -1; di <= 1; ++di)
        {
          const Index3 n = { i + di, j + dj, k };
          if (!g.Contains(n))
          {
            continue;
          }
          const std::size_t at = g.Offset(n[0], n[1], n[2]);
          if (role[at] == Edge)
          {
            organ += image.V[at];
            ++organCount;
          }
          else if (role[at] == Beyond)
          {
            around += image.V[at];
            ++aroundCount;
          }
        }
      }
      if (organCount > 0 && aroundCount > 0 &&
        std::abs(value - organ / organCount) <= std::abs(value - around / aroundCount))
      {
        added.push_back(o);
      }
    });
  for (std::size_t o : added)
  {
    mask.V[o] = 1;
  }
}
} // namespace seg
} // namespace ra

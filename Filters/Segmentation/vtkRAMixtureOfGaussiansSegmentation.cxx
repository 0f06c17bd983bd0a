#include "vtkRAMixtureOfGaussiansSegmentation.h"

#include <cmath>
#include <sstream>

#include "RAIntensityMixture.h"
#include "RASeedCheck.h"
#include "RAVolume.h"
#include "vtkRAOrganPreset.h"

#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMath.h"
#include "vtkObjectFactory.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>
#include <array>
#include <cmath>

vtkStandardNewMacro(vtkRAMixtureOfGaussiansSegmentation);

vtkRAMixtureOfGaussiansSegmentation::vtkRAMixtureOfGaussiansSegmentation() = default;

void vtkRAMixtureOfGaussiansSegmentation::SetPreset(vtkRAOrganPreset* preset)
{
  if (!preset)
  {
    return;
  }
  this->SetLowerIntensity(preset->GetLowerIntensity());
  this->SetUpperIntensity(preset->GetUpperIntensity());
  this->SetSmoothingSigma(preset->GetSmoothingSigma());
  this->SetSamplingRadius(preset->GetSamplingRadius());
  this->SetOpeningRadius(preset->GetOpeningRadius());
  this->SetClosingRadius(preset->GetClosingRadius());
  this->SetMaximumVolume(preset->GetMaximumVolume());
}

int vtkRAMixtureOfGaussiansSegmentation::RequestInformation(vtkInformation*,
  vtkInformationVector**,
  vtkInformationVector* outputVector)
{
  vtkDataObject::SetPointDataActiveScalarInfo(
    outputVector->GetInformationObject(0), VTK_UNSIGNED_CHAR, 1);
  return 1;
}

int vtkRAMixtureOfGaussiansSegmentation::RequestData(vtkInformation*,
  vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  using namespace ra::seg;
  vtkImageData* ct = vtkImageData::GetData(inputVector[0]);
  vtkImageData* output = vtkImageData::GetData(outputVector);
  this->SegmentedVolume = 0;
  if (this->LowerIntensity >= this->UpperIntensity)
  {
    vtkErrorMacro("The intensity window [" << this->LowerIntensity << ", " << this->UpperIntensity
                                           << "] HU is empty.");
    return 0;
  }
  Index3 seed;
  const std::string problem = CheckCTAndSeed(ct, this->SeedPoint, seed);
  if (!problem.empty())
  {
    vtkErrorMacro("Cannot segment: " << problem << ".");
    return 0;
  }
  // Only the box that the organ can reach from the seed is read: three radii of a ball of the
  // largest plausible volume (an elongated organ seeded at one end still fits), plus what the
  // smoothing and the morphology need.
  Grid fullGrid;
  {
    int dims[3];
    ct->GetDimensions(dims);
    double spacing[3];
    ct->GetSpacing(spacing);
    fullGrid.Dims = { dims[0], dims[1], dims[2] };
    fullGrid.Spacing = { spacing[0], spacing[1], spacing[2] };
  }
  const double reachOfOrgan = 3 * std::cbrt(3 * this->MaximumVolume * 1000 / (4 * vtkMath::Pi())) +
    3 * this->SmoothingSigma + 4 * this->OpeningRadius + this->ClosingRadius;
  Box outer;
  outer.Lo = seed;
  outer.Hi = seed;
  outer = Grown(outer, reachOfOrgan, fullGrid);
  // Smoothed by sigma, the image holds no detail finer than sigma, so the start is found on a
  // grid of voxels up to sigma wide (block means of the CT, then smoothed: the blocks add at most
  // a twelfth of sigma squared to the blur) and refined to the CT's grid at the end. A 0.75 mm
  // CT and a 2 mm sigma give a quarter of the voxels.
  Grid fineGrid = fullGrid; // of the outer box
  for (int a = 0; a < 3; ++a)
  {
    fineGrid.Dims[a] = outer.Hi[a] - outer.Lo[a] + 1;
  }
  const std::array<int, 3> factors = CoarseningFactors(fineGrid, this->SmoothingSigma);
  const Scalar smoothed = Smooth(BlockMean(FromImage(ct, &outer), factors), this->SmoothingSigma);
  for (int a = 0; a < 3; ++a)
  {
    seed[a] = std::min((seed[a] - outer.Lo[a]) / factors[a], smoothed.G.Dims[a] - 1);
  }
  this->UpdateProgress(0.2);
  const double voxel = *std::max_element(smoothed.G.Spacing.begin(), smoothed.G.Spacing.end());
  this->SeedIntensity = MedianAround(smoothed, seed, voxel);
  if (this->SeedIntensity < this->LowerIntensity || this->SeedIntensity > this->UpperIntensity)
  {
    vtkErrorMacro("Cannot segment: the seed's intensity is "
      << this->SeedIntensity << " HU, outside the organ's window [" << this->LowerIntensity << ", "
      << this->UpperIntensity << "] HU: is the seed in "
      << (this->SeedIntensity < this->LowerIntensity ? "air or fat" : "bone or contrast") << "?");
    return 0;
  }

  // The intensity model is fitted around a centre, first the seed, then the centre of what it
  // gave (the voxel of the result nearest its centroid), until the centre settles: seeds
  // anywhere in the organ end with the same model.
  const Grid& g = smoothed.G;
  Mask mask;
  Box box;
  // Which intensities (a quarter-HU grid over the window) the organ's component takes: a model
  // that takes the same ones as the last round's gives the same mask, which is not made again.
  std::vector<char> accepted;
  bool unchanged = false;
  auto segmentAround = [&](const Index3& centre) -> std::string
  {
    // Samples: the ball around the centre, within the window widened by its width on each side.
    const double width = this->UpperIntensity - this->LowerIntensity;
    const double lo = this->LowerIntensity - width, hi = this->UpperIntensity + width;
    std::vector<float> samples;
    int reach[3];
    for (int a = 0; a < 3; ++a)
    {
      reach[a] = static_cast<int>(std::floor(this->SamplingRadius / g.Spacing[a]));
    }
    // Subsample large balls to about a million voxels: the histogram does not need more.
    const double ballVoxels = 4.19 * std::pow(this->SamplingRadius, 3) / g.VoxelVolume();
    const int step = std::max(1, static_cast<int>(std::cbrt(ballVoxels / 1e6)));
    for (int k = std::max(0, centre[2] - reach[2]);
         k <= std::min(g.Dims[2] - 1, centre[2] + reach[2]);
         k += step)
      for (int j = std::max(0, centre[1] - reach[1]);
           j <= std::min(g.Dims[1] - 1, centre[1] + reach[1]);
           j += step)
        for (int i = std::max(0, centre[0] - reach[0]);
             i <= std::min(g.Dims[0] - 1, centre[0] + reach[0]);
             i += step)
        {
          const double dx = (i - centre[0]) * g.Spacing[0], dy = (j - centre[1]) * g.Spacing[1],
                       dz = (k - centre[2]) * g.Spacing[2];
          const float v = smoothed(i, j, k);
          if (dx * dx + dy * dy + dz * dz <= this->SamplingRadius * this->SamplingRadius &&
            v >= lo && v <= hi)
          {
            samples.push_back(v);
          }
        }
    IntensityMixture mixture;
    if (!mixture.Fit(samples, this->NumberOfComponents, std::max(0.5, width / 200.0)))
    {
      std::ostringstream e;
      e << "too few voxels near the seed (" << samples.size()
        << ") have intensities near the window; is SamplingRadius too small?";
      return e.str();
    }
    // The organ's component: the one that explains the seed's neighbourhood best (summed
    // posteriors within about 10 mm), not just the seed voxel, which may sit on a vessel or a
    // darker patch.
    int organ = 0;
    {
      const double radius = std::max(10.0, 2 * voxel);
      std::vector<double> votes(mixture.Components().size(), 0.0);
      for (int k = std::max(0, centre[2] - 4); k <= std::min(g.Dims[2] - 1, centre[2] + 4); ++k)
        for (int j = std::max(0, centre[1] - 40); j <= std::min(g.Dims[1] - 1, centre[1] + 40); ++j)
          for (int i = std::max(0, centre[0] - 40); i <= std::min(g.Dims[0] - 1, centre[0] + 40);
               ++i)
          {
            const double dx = (i - centre[0]) * g.Spacing[0], dy = (j - centre[1]) * g.Spacing[1],
                         dz = (k - centre[2]) * g.Spacing[2];
            if (dx * dx + dy * dy + dz * dz > radius * radius)
            {
              continue;
            }
            for (std::size_t c = 0; c < votes.size(); ++c)
            {
              votes[c] += mixture.Posterior(static_cast<int>(c), smoothed(i, j, k));
            }
          }
      organ = static_cast<int>(std::max_element(votes.begin(), votes.end()) - votes.begin());
    }
    std::vector<char> taken;
    for (double v = this->LowerIntensity; v <= this->UpperIntensity; v += 0.25)
    {
      taken.push_back(mixture.Posterior(organ, v) >= this->MinimumPosterior);
    }
    unchanged = taken == accepted;
    if (unchanged)
    {
      return {};
    }
    accepted = taken;
    this->OrganMean = mixture.Components()[organ].Mean;
    this->OrganStandardDeviation = mixture.Components()[organ].Sigma;
    this->UpdateProgress(0.4);

    mask = Mask(g, 0);
    for (std::size_t n = 0; n < mask.V.size(); ++n)
    {
      const float v = smoothed.V[n];
      mask.V[n] = v >= this->LowerIntensity && v <= this->UpperIntensity &&
          mixture.Posterior(organ, v) >= this->MinimumPosterior
        ? 1
        : 0;
    }
    // Everything after the threshold happens in the box of the seed's connected part (grown by
    // what the morphology can reach): the rest of the scan cannot join the organ.
    box = Grown(BoundingBox(ComponentAt(mask, seed, this->OpeningRadius + 2 * voxel)),
      3 * this->OpeningRadius + this->ClosingRadius + 4 * voxel,
      g);
    if (box.Empty())
    {
      std::ostringstream e;
      e << "no voxel near the seed has the seed's tissue (" << this->OrganMean << " +- "
        << this->OrganStandardDeviation << " HU)";
      return e.str();
    }
    const Mask whole = mask;
    mask = Crop(whole, box);
    const Index3 localSeed = { seed[0] - box.Lo[0], seed[1] - box.Lo[1], seed[2] - box.Lo[2] };
    // The opening grows, a voxel at a time, while the seed's part is larger than the organ can be:
    // a leak into a touching structure of similar density passes through a neck that a larger
    // ball cuts (up to three times the preset's radius).
    const double voxelVolume = g.VoxelVolume() / 1000.0;
    const double smallest = *std::min_element(g.Spacing.begin(), g.Spacing.end());
    Mask part;
    for (double radius = this->OpeningRadius;; radius += smallest)
    {
      part = ComponentAt(Open(mask, radius), localSeed, radius + 2 * voxel);
      this->UsedOpeningRadius = radius;
      if (Count(part) * voxelVolume <= this->MaximumVolume ||
        radius > 3 * this->OpeningRadius + 2 * voxel || Count(part) == 0)
      {
        break;
      }
    }
    mask = part;
    this->UpdateProgress(0.6);
    if (Count(mask) == 0)
    {
      std::ostringstream e;
      e << "nothing like the seed's tissue (" << this->OrganMean << " +- "
        << this->OrganStandardDeviation << " HU) survives an opening of " << this->OpeningRadius
        << " mm near the seed: is the seed inside the organ?";
      return e.str();
    }
    return {};
  };
  Index3 centre = seed;
  for (int round = 0; round < 4; ++round)
  {
    const std::string failed = segmentAround(centre);
    if (!failed.empty())
    {
      vtkErrorMacro("Cannot segment: " << failed << ".");
      return 0;
    }
    if (unchanged)
    {
      break;
    }
    // The centroid of the result, and the result's voxel nearest it.
    double sum[3] = { 0, 0, 0 };
    long n = 0;
    const Grid& mg = mask.G;
    for (int k = 0; k < mg.Dims[2]; ++k)
      for (int j = 0; j < mg.Dims[1]; ++j)
        for (int i = 0; i < mg.Dims[0]; ++i)
          if (mask(i, j, k))
          {
            sum[0] += i;
            sum[1] += j;
            sum[2] += k;
            ++n;
          }
    Index3 next = centre;
    double best = HUGE_VAL;
    for (int k = 0; k < mg.Dims[2]; ++k)
      for (int j = 0; j < mg.Dims[1]; ++j)
        for (int i = 0; i < mg.Dims[0]; ++i)
          if (mask(i, j, k))
          {
            const double d = std::pow((i - sum[0] / n) * g.Spacing[0], 2) +
              std::pow((j - sum[1] / n) * g.Spacing[1], 2) +
              std::pow((k - sum[2] / n) * g.Spacing[2], 2);
            if (d < best)
            {
              best = d;
              next = { i + box.Lo[0], j + box.Lo[1], k + box.Lo[2] };
            }
          }
    const double moved = std::sqrt(std::pow((next[0] - centre[0]) * g.Spacing[0], 2) +
      std::pow((next[1] - centre[1]) * g.Spacing[1], 2) +
      std::pow((next[2] - centre[2]) * g.Spacing[2], 2));
    centre = next;
    if (moved <= 2 * voxel)
    {
      break;
    }
  }
  Mask result(g, 0);
  Paste(FillHoles(Close(mask, this->ClosingRadius)), box, result);
  this->UpdateProgress(0.9);
  const Box reached = BoundingBox(result);
  for (int a = 0; a < 3; ++a)
  {
    if ((reached.Lo[a] == 0 && outer.Lo[a] > 0) ||
      (reached.Hi[a] == g.Dims[a] - 1 && outer.Hi[a] < fullGrid.Dims[a] - 1))
    {
      vtkWarningMacro("The segmentation reaches " << reachOfOrgan
                                                  << " mm from the seed, as far as an organ of at "
                                                     "most MaximumVolume can: it has leaked, or "
                                                     "MaximumVolume is too small.");
      break;
    }
  }
  const Mask refined = Refine(result, factors, fineGrid);
  this->SegmentedVolume = Count(refined) * fullGrid.VoxelVolume() / 1000.0;
  Mask scan(fullGrid, 0);
  Paste(refined, outer, scan);
  ToImage(scan, ct, output);
  this->UpdateProgress(1.0);
  return 1;
}

void vtkRAMixtureOfGaussiansSegmentation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "SeedPoint: " << this->SeedPoint[0] << " " << this->SeedPoint[1] << " "
     << this->SeedPoint[2] << "\n";
  os << indent << "LowerIntensity: " << this->LowerIntensity << "\n";
  os << indent << "UpperIntensity: " << this->UpperIntensity << "\n";
  os << indent << "SmoothingSigma: " << this->SmoothingSigma << "\n";
  os << indent << "SamplingRadius: " << this->SamplingRadius << "\n";
  os << indent << "NumberOfComponents: " << this->NumberOfComponents << "\n";
  os << indent << "MinimumPosterior: " << this->MinimumPosterior << "\n";
  os << indent << "OpeningRadius: " << this->OpeningRadius << "\n";
  os << indent << "ClosingRadius: " << this->ClosingRadius << "\n";
  os << indent << "MaximumVolume: " << this->MaximumVolume << "\n";
  os << indent << "UsedOpeningRadius: " << this->UsedOpeningRadius << "\n";
  os << indent << "OrganMean: " << this->OrganMean << "\n";
  os << indent << "OrganStandardDeviation: " << this->OrganStandardDeviation << "\n";
  os << indent << "SegmentedVolume: " << this->SegmentedVolume << "\n";
}

#include "vtkRAMixtureOfGaussiansSegmentation.h"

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
#include <functional>
#include <sstream>
#include <string>

vtkStandardNewMacro(vtkRAMixtureOfGaussiansSegmentation);

namespace
{
using ra::seg::Box;
using ra::seg::Grid;
using ra::seg::Index3;
using ra::seg::IntensityMixture;
using ra::seg::Mask;
using ra::seg::Scalar;

/// The settings of a mixture-of-Gaussians start, as the filter has them.
struct MixtureSettings
{
  double LowerIntensity, UpperIntensity, SamplingRadius;
  int NumberOfComponents;
  double MinimumPosterior, OpeningRadius, ClosingRadius, MaximumVolume;
};

/// The organ around a centre: a mixture of Gaussians fitted to the intensities of a ball
/// around it, its organ component thresholded by posterior, and the seed's connected part
/// opened until it is no larger than the organ can be.
class MixtureStart
{
public:
  MixtureStart(const Scalar& smoothed, const Index3& seed, const MixtureSettings& settings)
    : Smoothed(smoothed)
    , G(smoothed.G)
    , Seed(seed)
    , Settings(settings)
    , Voxel(*std::max_element(G.Spacing.begin(), G.Spacing.end()))
  {
  }

  /// The organ fitted around \a centre into Mask and Box; the empty string, or why it failed.
  /// Unchanged says the model took the same intensities as the last call's (Mask stays).
  std::string Around(const Index3& centre, const std::function<void(double)>& progress)
  {
    IntensityMixture mixture;
    const double width = Settings.UpperIntensity - Settings.LowerIntensity;
    const std::vector<float> samples = Samples(centre);
    if (!mixture.Fit(samples, Settings.NumberOfComponents, std::max(0.5, width / 200.0)))
    {
      std::ostringstream e;
      e << "too few voxels near the seed (" << samples.size()
        << ") have intensities near the window; is SamplingRadius too small?";
      return e.str();
    }
    const int organ = OrganComponent(mixture, centre);
    // Which intensities (a quarter-HU grid over the window) the organ's component takes: a
    // model that takes the same ones as the last round's gives the same mask.
    std::vector<char> taken;
    for (double v = Settings.LowerIntensity; v <= Settings.UpperIntensity; v += 0.25)
    {
      taken.push_back(mixture.Posterior(organ, v) >= Settings.MinimumPosterior);
    }
    Unchanged = taken == Accepted;
    if (Unchanged)
    {
      return {};
    }
    Accepted = taken;
    OrganMean = mixture.Components()[organ].Mean;
    OrganStandardDeviation = mixture.Components()[organ].Sigma;
    progress(0.4);
    const std::string failed = Threshold(mixture, organ);
    if (!failed.empty())
    {
      return failed;
    }
    OpenToSize();
    progress(0.6);
    if (Count(Mask) == 0)
    {
      std::ostringstream e;
      e << "nothing like the seed's tissue (" << OrganMean << " +- " << OrganStandardDeviation
        << " HU) survives an opening of " << Settings.OpeningRadius
        << " mm near the seed: is the seed inside the organ?";
      return e.str();
    }
    return {};
  }

  /// The voxel of the organ nearest its centroid, on the whole grid.
  Index3 Centre(const Index3& from) const
  {
    double sum[3] = { 0, 0, 0 };
    long n = 0;
    const Grid& mg = Mask.G;
    for (int k = 0; k < mg.Dims[2]; ++k)
      for (int j = 0; j < mg.Dims[1]; ++j)
        for (int i = 0; i < mg.Dims[0]; ++i)
          if (Mask(i, j, k))
          {
            sum[0] += i;
            sum[1] += j;
            sum[2] += k;
            ++n;
          }
    Index3 next = from;
    double best = HUGE_VAL;
    for (int k = 0; k < mg.Dims[2]; ++k)
      for (int j = 0; j < mg.Dims[1]; ++j)
        for (int i = 0; i < mg.Dims[0]; ++i)
          if (Mask(i, j, k))
          {
            const double d = std::pow((i - sum[0] / n) * G.Spacing[0], 2) +
              std::pow((j - sum[1] / n) * G.Spacing[1], 2) +
              std::pow((k - sum[2] / n) * G.Spacing[2], 2);
            if (d < best)
            {
              best = d;
              next = { i + Box.Lo[0], j + Box.Lo[1], k + Box.Lo[2] };
            }
          }
    return next;
  }

  ra::seg::Mask Mask; ///< the organ, in Box
  ra::seg::Box Box;
  bool Unchanged = false;
  double OrganMean = 0, OrganStandardDeviation = 0, UsedOpeningRadius = 0;

private:
  /// The ball around \a centre, within the window widened by its width on each side.
  std::vector<float> Samples(const Index3& centre) const
  {
    const double width = Settings.UpperIntensity - Settings.LowerIntensity;
    const double lo = Settings.LowerIntensity - width, hi = Settings.UpperIntensity + width;
    const double r = Settings.SamplingRadius;
    std::vector<float> samples;
    int reach[3];
    for (int a = 0; a < 3; ++a)
    {
      reach[a] = static_cast<int>(std::floor(r / G.Spacing[a]));
    }
    // Subsample large balls to about a million voxels: the histogram does not need more.
    const double ballVoxels = 4.19 * std::pow(r, 3) / G.VoxelVolume();
    const int step = std::max(1, static_cast<int>(std::cbrt(ballVoxels / 1e6)));
    for (int k = std::max(0, centre[2] - reach[2]);
         k <= std::min(G.Dims[2] - 1, centre[2] + reach[2]);
         k += step)
      for (int j = std::max(0, centre[1] - reach[1]);
           j <= std::min(G.Dims[1] - 1, centre[1] + reach[1]);
           j += step)
        for (int i = std::max(0, centre[0] - reach[0]);
             i <= std::min(G.Dims[0] - 1, centre[0] + reach[0]);
             i += step)
        {
          const double dx = (i - centre[0]) * G.Spacing[0], dy = (j - centre[1]) * G.Spacing[1],
                       dz = (k - centre[2]) * G.Spacing[2];
          const float v = Smoothed(i, j, k);
          if (dx * dx + dy * dy + dz * dz <= r * r && v >= lo && v <= hi)
          {
            samples.push_back(v);
          }
        }
    return samples;
  }

  /// The organ's component: the one that explains the centre's neighbourhood best (summed
  /// posteriors within about 10 mm), not just the centre voxel, which may sit on a vessel or a
  /// darker patch.
  int OrganComponent(const IntensityMixture& mixture, const Index3& centre) const
  {
    const double radius = std::max(10.0, 2 * Voxel);
    std::vector<double> votes(mixture.Components().size(), 0.0);
    for (int k = std::max(0, centre[2] - 4); k <= std::min(G.Dims[2] - 1, centre[2] + 4); ++k)
      for (int j = std::max(0, centre[1] - 40); j <= std::min(G.Dims[1] - 1, centre[1] + 40); ++j)
        for (int i = std::max(0, centre[0] - 40); i <= std::min(G.Dims[0] - 1, centre[0] + 40); ++i)
        {
          const double dx = (i - centre[0]) * G.Spacing[0], dy = (j - centre[1]) * G.Spacing[1],
                       dz = (k - centre[2]) * G.Spacing[2];
          if (dx * dx + dy * dy + dz * dz > radius * radius)
          {
            continue;
          }
          for (std::size_t c = 0; c < votes.size(); ++c)
          {
            votes[c] += mixture.Posterior(static_cast<int>(c), Smoothed(i, j, k));
          }
        }
    return static_cast<int>(std::max_element(votes.begin(), votes.end()) - votes.begin());
  }

  /// The window's voxels the organ's component takes, cropped to the box of the seed's
  /// connected part (grown by what the morphology can reach): the rest of the scan cannot join
  /// the organ.
  std::string Threshold(const IntensityMixture& mixture, int organ)
  {
    ra::seg::Mask mask(G, 0);
    for (std::size_t n = 0; n < mask.V.size(); ++n)
    {
      const float v = Smoothed.V[n];
      mask.V[n] = v >= Settings.LowerIntensity && v <= Settings.UpperIntensity &&
          mixture.Posterior(organ, v) >= Settings.MinimumPosterior
        ? 1
        : 0;
    }
    Box = ra::seg::Grown(
      ra::seg::BoundingBox(ra::seg::ComponentAt(mask, Seed, Settings.OpeningRadius + 2 * Voxel)),
      3 * Settings.OpeningRadius + Settings.ClosingRadius + 4 * Voxel,
      G);
    if (Box.Empty())
    {
      std::ostringstream e;
      e << "no voxel near the seed has the seed's tissue (" << OrganMean << " +- "
        << OrganStandardDeviation << " HU)";
      return e.str();
    }
    Mask = ra::seg::Crop(mask, Box);
    return {};
  }

  /// The opening grows, a voxel at a time, while the seed's part is larger than the organ can
  /// be: a leak into a touching structure of similar density passes through a neck that a
  /// larger ball cuts (up to three times the preset's radius).
  void OpenToSize()
  {
    const Index3 localSeed = { Seed[0] - Box.Lo[0], Seed[1] - Box.Lo[1], Seed[2] - Box.Lo[2] };
    const double voxelVolume = G.VoxelVolume() / 1000.0;
    const double smallest = *std::min_element(G.Spacing.begin(), G.Spacing.end());
    ra::seg::Mask part;
    for (double radius = Settings.OpeningRadius;; radius += smallest)
    {
      part = ra::seg::ComponentAt(ra::seg::Open(Mask, radius), localSeed, radius + 2 * Voxel);
      UsedOpeningRadius = radius;
      if (Count(part) * voxelVolume <= Settings.MaximumVolume ||
        radius > 3 * Settings.OpeningRadius + 2 * Voxel || Count(part) == 0)
      {
        break;
      }
    }
    Mask = part;
  }

  static std::size_t Count(const ra::seg::Mask& m) { return ra::seg::Count(m); }

  const Scalar& Smoothed;
  const Grid& G;
  const Index3 Seed;
  const MixtureSettings& Settings;
  const double Voxel;
  /// The intensities the last model took (see Around).
  std::vector<char> Accepted;
};
}

vtkRAMixtureOfGaussiansSegmentation::vtkRAMixtureOfGaussiansSegmentation()
{
  this->SmoothingSigma = 1.5;
}

void vtkRAMixtureOfGaussiansSegmentation::SetPreset(vtkRAOrganPreset* preset)
{
  this->Superclass::SetPreset(preset);
  if (!preset)
  {
    return;
  }
  this->SetSamplingRadius(preset->GetSamplingRadius());
  this->SetOpeningRadius(preset->GetOpeningRadius());
  this->SetClosingRadius(preset->GetClosingRadius());
  this->SetMaximumVolume(preset->GetMaximumVolume());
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
  const MixtureSettings settings{ this->LowerIntensity,
    this->UpperIntensity,
    this->SamplingRadius,
    this->NumberOfComponents,
    this->MinimumPosterior,
    this->OpeningRadius,
    this->ClosingRadius,
    this->MaximumVolume };
  MixtureStart start(smoothed, seed, settings);
  auto progress = [this](double done) { this->UpdateProgress(done); };
  Index3 centre = seed;
  for (int round = 0; round < 4; ++round)
  {
    const std::string failed = start.Around(centre, progress);
    this->OrganMean = start.OrganMean;
    this->OrganStandardDeviation = start.OrganStandardDeviation;
    this->UsedOpeningRadius = start.UsedOpeningRadius;
    if (!failed.empty())
    {
      vtkErrorMacro("Cannot segment: " << failed << ".");
      return 0;
    }
    if (start.Unchanged)
    {
      break;
    }
    const Index3 next = start.Centre(centre);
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
  Paste(FillHoles(Close(start.Mask, this->ClosingRadius)), start.Box, result);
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
  os << indent << "SamplingRadius: " << this->SamplingRadius << "\n";
  os << indent << "NumberOfComponents: " << this->NumberOfComponents << "\n";
  os << indent << "MinimumPosterior: " << this->MinimumPosterior << "\n";
  os << indent << "OpeningRadius: " << this->OpeningRadius << "\n";
  os << indent << "ClosingRadius: " << this->ClosingRadius << "\n";
  os << indent << "MaximumVolume: " << this->MaximumVolume << "\n";
  os << indent << "UsedOpeningRadius: " << this->UsedOpeningRadius << "\n";
  os << indent << "OrganMean: " << this->OrganMean << "\n";
  os << indent << "OrganStandardDeviation: " << this->OrganStandardDeviation << "\n";
}

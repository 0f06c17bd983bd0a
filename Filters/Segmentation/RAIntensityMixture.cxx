#include "RAIntensityMixture.h"

#include <algorithm>
#include <cmath>

namespace ra
{
namespace seg
{
double GaussianComponent::Density(double x) const
{
  const double z = (x - this->Mean) / this->Sigma;
  return this->Weight * std::exp(-0.5 * z * z) / (this->Sigma * 2.5066282746310002);
}

bool IntensityMixture::Fit(const std::vector<float>& samples,
  int components,
  double binWidth,
  int iterations)
{
  this->Parts.clear();
  if (samples.size() < static_cast<std::size_t>(10 * components) || components < 1)
  {
    return false;
  }
  const auto range = std::minmax_element(samples.begin(), samples.end());
  const double lo = *range.first, hi = *range.second;
  if (hi - lo < binWidth * components)
  {
    return false;
  }
  const int bins = static_cast<int>(std::ceil((hi - lo) / binWidth)) + 1;
  std::vector<double> count(bins, 0.0), centre(bins);
  for (int b = 0; b < bins; ++b)
  {
    centre[b] = lo + (b + 0.5) * binWidth;
  }
  for (float s : samples)
  {
    count[std::min(bins - 1, static_cast<int>((s - lo) / binWidth))] += 1;
  }
  // Start: equal weights, means at the (c + 0.5) / K quantiles, a common spread.
  std::vector<float> sorted(samples);
  std::sort(sorted.begin(), sorted.end());
  const double total = static_cast<double>(samples.size());
  const double spread = std::max(binWidth, (hi - lo) / (2.0 * components));
  for (int c = 0; c < components; ++c)
  {
    GaussianComponent g;
    g.Weight = 1.0 / components;
    g.Mean = sorted[static_cast<std::size_t>((c + 0.5) / components * (sorted.size() - 1))];
    g.Sigma = spread;
    this->Parts.push_back(g);
  }
  const double minSigma = binWidth;
  // Responsibilities of every occupied bin, computed once per iteration and used for the
  // weights, the means and then the spreads about the new means.
  std::vector<double> resp(static_cast<std::size_t>(bins) * components);
  double previous = -1e300;
  for (int it = 0; it < iterations; ++it)
  {
    std::vector<double> w(components, 0.0), m(components, 0.0), v(components, 0.0);
    double logLikelihood = 0;
    for (int b = 0; b < bins; ++b)
    {
      double* r = &resp[static_cast<std::size_t>(b) * components];
      std::fill(r, r + components, 0.0);
      if (count[b] == 0)
      {
        continue;
      }
      double sum = 0;
      for (int c = 0; c < components; ++c)
      {
        r[c] = this->Parts[c].Density(centre[b]);
        sum += r[c];
      }
      if (sum <= 0)
      {
        continue;
      }
      logLikelihood += count[b] * std::log(sum);
      for (int c = 0; c < components; ++c)
      {
        r[c] *= count[b] / sum;
        w[c] += r[c];
        m[c] += r[c] * centre[b];
      }
    }
    for (int c = 0; c < components; ++c)
    {
      m[c] = w[c] > 0 ? m[c] / w[c] : this->Parts[c].Mean;
    }
    for (int b = 0; b < bins; ++b)
    {
      const double* r = &resp[static_cast<std::size_t>(b) * components];
      for (int c = 0; c < components; ++c)
      {
        const double d = centre[b] - m[c];
        v[c] += r[c] * d * d;
      }
    }
    for (int c = 0; c < components; ++c)
    {
      if (w[c] <= 0)
      {
        continue;
      }
      this->Parts[c].Weight = w[c] / total;
      this->Parts[c].Mean = m[c];
      this->Parts[c].Sigma = std::max(minSigma, std::sqrt(v[c] / w[c]));
    }
    if (std::abs(logLikelihood - previous) < 1e-7 * std::abs(logLikelihood))
    {
      break;
    }
    previous = logLikelihood;
  }
  std::sort(this->Parts.begin(),
    this->Parts.end(),
    [](const GaussianComponent& a, const GaussianComponent& b) { return a.Mean < b.Mean; });
  return true;
}

double IntensityMixture::Posterior(int c, double x) const
{
  double sum = 0;
  for (const GaussianComponent& g : this->Parts)
  {
    sum += g.Density(x);
  }
  return sum > 0 ? this->Parts[c].Density(x) / sum : 0.0;
}

int IntensityMixture::MostProbable(double x) const
{
  int best = 0;
  double bestDensity = -1;
  for (int c = 0; c < static_cast<int>(this->Parts.size()); ++c)
  {
    const double d = this->Parts[c].Density(x);
    if (d > bestDensity)
    {
      bestDensity = d;
      best = c;
    }
  }
  return best;
}
} // namespace seg
} // namespace ra

// Private: a one-dimensional Gaussian mixture fitted by expectation-maximisation on a histogram
// (deterministic: initial means at quantiles, no random restarts). Used for the intensity model of
// the mixture-of-Gaussians start and of the deformation's boundary search.
#ifndef RAIntensityMixture_h
#define RAIntensityMixture_h

#include <vector>

namespace ra
{
namespace seg
{
struct GaussianComponent
{
  double Weight = 0, Mean = 0, Sigma = 1;
  double Density(double x) const;
};

class IntensityMixture
{
public:
  /// Fits \a components Gaussians to \a samples (histogram of \a binWidth); returns false when
  /// there are too few distinct samples.
  bool Fit(const std::vector<float>& samples,
    int components,
    double binWidth = 1.0,
    int iterations = 200);

  const std::vector<GaussianComponent>& Components() const { return this->Parts; }

  /// Posterior probability of component \a c at intensity \a x.
  double Posterior(int c, double x) const;

  /// The component most probable at \a x.
  int MostProbable(double x) const;

private:
  std::vector<GaussianComponent> Parts;
};
} // namespace seg
} // namespace ra

#endif

#include "vtkRAPropagationLearningSegmentation.h"

#include "RASeedCheck.h"
#include "RASliceRaster.h"
#include "RAVolume.h"
#include "vtkRALabelMapToContours.h"
#include "vtkRAOrganPreset.h"

#include "vtkCellArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMath.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <opencv2/imgproc.hpp>
#include <opencv2/ml.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <string>
#include <utility>

vtkStandardNewMacro(vtkRAPropagationLearningSegmentation);

namespace
{
using ra::seg::Grid;
using ra::seg::Index3;
using ra::seg::Mask;
using ra::seg::Scalar;

constexpr int NumberOfFeatures = 4;

/// One slice's per-pixel features, CV_32FC(NumberOfFeatures), scaled by the organ's statistics.
cv::Mat SliceFeatures(const Scalar& smoothed, int k, double mean, double scale)
{
  const Grid& g = smoothed.G;
  cv::Mat intensity(
    g.Dims[1], g.Dims[0], CV_32F, const_cast<float*>(smoothed.V.data() + g.SliceSize() * k));
  // A local window of about 5 mm (at least 3 pixels) for the mean and deviation.
  const int window = std::max(3, 2 * static_cast<int>(std::lround(2.5 / g.Spacing[0])) + 1);
  cv::Mat localMean, localSquare;
  cv::blur(intensity, localMean, cv::Size(window, window), cv::Point(-1, -1), cv::BORDER_REPLICATE);
  cv::blur(intensity.mul(intensity),
    localSquare,
    cv::Size(window, window),
    cv::Point(-1, -1),
    cv::BORDER_REPLICATE);
  cv::Mat variance = cv::max(localSquare - localMean.mul(localMean), 0.0f);
  cv::Mat deviation;
  cv::sqrt(variance, deviation);
  cv::Mat dx, dy, gradient;
  cv::Sobel(intensity, dx, CV_32F, 1, 0, 3, 1.0 / (8 * g.Spacing[0]), 0, cv::BORDER_REPLICATE);
  cv::Sobel(intensity, dy, CV_32F, 0, 1, 3, 1.0 / (8 * g.Spacing[1]), 0, cv::BORDER_REPLICATE);
  cv::magnitude(dx, dy, gradient);
  // Gradients in HU per mm, scaled to HU per 3 mm so all features share a range.
  const float s = static_cast<float>(1.0 / scale);
  const float m = static_cast<float>(mean);
  std::vector<cv::Mat> channels = {
    (intensity - m) * s, (localMean - m) * s, deviation * s, gradient * (3.0f * s)
  };
  cv::Mat features;
  cv::merge(channels, features);
  return features;
}

cv::Mat SliceOf(const Mask& mask, int k)
{
  const Grid& g = mask.G;
  return cv::Mat(
    g.Dims[1], g.Dims[0], CV_8U, const_cast<std::uint8_t*>(mask.V.data() + g.SliceSize() * k))
    .clone();
}

cv::Mat Ball(double radius, const Grid& g)
{
  const int rx = std::max(0, static_cast<int>(std::lround(radius / g.Spacing[0])));
  const int ry = std::max(0, static_cast<int>(std::lround(radius / g.Spacing[1])));
  return cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * rx + 1, 2 * ry + 1));
}

cv::Mat Grow(const cv::Mat& region, double radius, const Grid& g)
{
  cv::Mat out;
  cv::dilate(region, out, Ball(radius, g));
  return out;
}

cv::Mat Shrink(const cv::Mat& region, double radius, const Grid& g)
{
  cv::Mat out;
  cv::erode(region, out, Ball(radius, g), cv::Point(-1, -1), 1, cv::BORDER_CONSTANT, 0);
  return out;
}

void FillSliceHoles(cv::Mat& region)
{
  cv::Mat padded;
  cv::copyMakeBorder(region, padded, 1, 1, 1, 1, cv::BORDER_CONSTANT, 0);
  cv::floodFill(padded, cv::Point(0, 0), 2);
  cv::Mat inner = padded(cv::Rect(1, 1, region.cols, region.rows));
  region = (inner != 2) / 255;
}

/// Keeps the 8-connected parts of \a region for which \a keep(pixels, pixels also in \a mask)
/// holds.
template<typename Keep>
cv::Mat PartsWhere(const cv::Mat& region, const cv::Mat& mask, Keep keep)
{
  cv::Mat labels;
  const int n = cv::connectedComponents(region, labels, 8, CV_32S);
  std::vector<int> size(n, 0), hits(n, 0);
  for (int j = 0; j < region.rows; ++j)
  {
    for (int i = 0; i < region.cols; ++i)
    {
      const int l = labels.at<int>(j, i);
      ++size[l];
      hits[l] += mask.at<std::uint8_t>(j, i) ? 1 : 0;
    }
  }
  std::vector<char> kept(n, 0);
  for (int l = 1; l < n; ++l)
  {
    kept[l] = keep(size[l], hits[l]) ? 1 : 0;
  }
  cv::Mat out = cv::Mat::zeros(region.size(), CV_8U);
  for (int j = 0; j < region.rows; ++j)
  {
    for (int i = 0; i < region.cols; ++i)
    {
      out.at<std::uint8_t>(j, i) = kept[labels.at<int>(j, i)];
    }
  }
  return out;
}

/// Keeps the 8-connected parts of \a region that overlap \a reference.
cv::Mat PartsOverlapping(const cv::Mat& region, const cv::Mat& reference)
{
  return PartsWhere(region, reference, [](int, int hits) { return hits > 0; });
}

/// Up to \a limit pixels of \a where (evenly spaced in scan order) as feature rows.
void Sample(const cv::Mat& features,
  const cv::Mat& where,
  int limit,
  int label,
  cv::Mat& samples,
  std::vector<int>& labels)
{
  const int count = cv::countNonZero(where);
  if (count == 0)
  {
    return;
  }
  const double step = std::max(1.0, static_cast<double>(count) / limit);
  double next = 0;
  int seen = 0;
  for (int j = 0; j < where.rows; ++j)
  {
    for (int i = 0; i < where.cols; ++i)
    {
      if (!where.at<std::uint8_t>(j, i))
      {
        continue;
      }
      if (seen++ >= next)
      {
        next += step;
        const float* f = features.ptr<float>(j) + NumberOfFeatures * i;
        samples.push_back(cv::Mat(1, NumberOfFeatures, CV_32F, const_cast<float*>(f)).clone());
        labels.push_back(label);
      }
    }
  }
}

struct SampleSet
{
  cv::Mat Samples;
  std::vector<int> Labels;
};

/// Positives in \a inside, negatives in \a band, of one slice.
SampleSet SamplesOf(const cv::Mat& features, const cv::Mat& inside, const cv::Mat& band, int limit)
{
  SampleSet set;
  Sample(features, inside, limit, 1, set.Samples, set.Labels);
  Sample(features, band, limit, 0, set.Samples, set.Labels);
  return set;
}

/// The settings of a propagation, as the filter has them.
struct PropagationSettings
{
  double SmoothingSigma, LowerIntensity, UpperIntensity;
  double MaximumBoundaryShift, MaximumWallTilt, MinimumSliceArea;
  int MaximumSamplesPerClass;
  double SVMC, SVMGamma, MinimumSeedAgreement;
};

/// The region of the start on the seed's slice \a k0 (or the user's drawing there): the
/// start's part that holds the seed, or the part nearest it.
cv::Mat SeedSliceRegion(const Mask& start, const Index3& seed, const std::map<int, cv::Mat>& edited)
{
  const Grid& g = start.G;
  const int k0 = seed[2];
  if (edited.count(k0))
  {
    return edited.at(k0);
  }
  cv::Mat slice = SliceOf(start, k0);
  cv::Mat labels;
  cv::connectedComponents(slice, labels, 8, CV_32S);
  int label = labels.at<int>(seed[1], seed[0]);
  if (label == 0)
  {
    // The seed fell just outside the start: its nearest part.
    double best = 1e300;
    for (int j = 0; j < slice.rows; ++j)
      for (int i = 0; i < slice.cols; ++i)
      {
        const double d = std::hypot((i - seed[0]) * g.Spacing[0], (j - seed[1]) * g.Spacing[1]);
        if (labels.at<int>(j, i) > 0 && d < best)
        {
          best = d;
          label = labels.at<int>(j, i);
        }
      }
  }
  return label > 0 ? cv::Mat((labels == label) / 255) : cv::Mat::zeros(slice.size(), CV_8U);
}

/// The SVM's verdict on the pixels of \a zone.
cv::Mat Predict(const cv::ml::SVM& svm, const cv::Mat& features, const cv::Mat& zone)
{
  cv::Mat out = cv::Mat::zeros(zone.size(), CV_8U);
  std::vector<cv::Point> where;
  cv::findNonZero(zone, where);
  if (where.empty())
  {
    return out;
  }
  cv::Mat rows(static_cast<int>(where.size()), NumberOfFeatures, CV_32F);
  for (std::size_t n = 0; n < where.size(); ++n)
  {
    std::copy_n(features.ptr<float>(where[n].y) + NumberOfFeatures * where[n].x,
      NumberOfFeatures,
      rows.ptr<float>(static_cast<int>(n)));
  }
  cv::Mat predicted;
  svm.predict(rows, predicted);
  for (std::size_t n = 0; n < where.size(); ++n)
  {
    out.at<std::uint8_t>(where[n]) = predicted.at<float>(static_cast<int>(n)) > 0.5f ? 1 : 0;
  }
  return out;
}

/// Slice-by-slice propagation learning (paper §3): from the seed slice outward both ways, each
/// slice classified by an SVM trained on the slice before and on this slice's likely inside
/// and outside, as the previous region predicts them.
class Propagation
{
public:
  Propagation(vtkImageData* ct, const PropagationSettings& settings, std::map<int, cv::Mat> edited)
    : Settings(settings)
    , Smoothed(ra::seg::FromImage(ct))
    , G(Smoothed.G)
    , Result(G, 0)
    , Edited(std::move(edited))
    , IsSmoothed(G.Dims[2], 0)
    , Shift(settings.MaximumBoundaryShift > 0
          ? settings.MaximumBoundaryShift
          : G.Spacing[2] * std::tan(vtkMath::RadiansFromDegrees(settings.MaximumWallTilt)))
    , Band(std::max(2.0 * std::max(G.Spacing[0], G.Spacing[1]), 5.0))
    , Pixel(std::max(G.Spacing[0], G.Spacing[1]))
    , PixelArea(G.Spacing[0] * G.Spacing[1])
  {
  }

  /// The organ's intensity statistics on the seed slice \a k0, in \a region0, which scale every
  /// feature.
  void MeasureOrgan(int k0, const cv::Mat& region0)
  {
    SmoothSlice(k0);
    cv::Mat intensity(G.Dims[1], G.Dims[0], CV_32F, Smoothed.V.data() + G.SliceSize() * k0);
    cv::Scalar m, s;
    cv::meanStdDev(intensity, m, s, region0);
    Mean = m[0];
    Spread = std::max(10.0, s[0]);
  }

  /// The seed slice: trained on the start's region and a band around it. The start may miss
  /// the organ's rim where it is darker: negatives are taken beyond a gap as wide as the
  /// boundary may shift between slices (at most a pixel and a band), and the gap is classified,
  /// not assumed outside.
  void SeedSlice(int k0, const cv::Mat& region0)
  {
    Features0 = SliceFeatures(Smoothed, k0, Mean, Spread);
    SeedRegion = region0;
    if (!Edited.count(k0))
    {
      const double gap = std::max(Pixel, std::min(Shift, Pixel + Band));
      const cv::Mat inner = Shrink(region0, Pixel, G);
      const cv::Mat grown = Grow(region0, gap, G);
      const cv::Mat ring = Grow(region0, gap + Band, G) & ~grown;
      SampleSet training = SamplesOf(Features0,
        cv::countNonZero(inner) >= 10 ? inner : region0,
        ring,
        Settings.MaximumSamplesPerClass);
      SeedModel = Train(training);
      cv::Mat classified = Classify(SeedModel, Features0, grown) & Windowed(k0);
      cv::Mat cleaned = CleanUp(classified, Shrink(region0, Pixel, G) | (region0 & classified));
      if (cv::countNonZero(cleaned) * PixelArea >= Settings.MinimumSliceArea)
      {
        SeedRegion = cleaned;
      }
      ++ClassifiedSlices;
    }
    else
    {
      ++EditedSlices;
    }
    Store(k0, SeedRegion);
    FirstSlice = LastSlice = k0;
  }

  /// Outward from the seed slice \a k0 in \a direction, until a region is too small.
  void Propagate(int k0, int direction, const std::function<void()>& sliceDone)
  {
    cv::Mat previous = SeedRegion;
    cv::Mat previousFeatures = Features0;
    for (int k = k0 + direction; k >= 0 && k < G.Dims[2]; k += direction)
    {
      cv::Mat region;
      SmoothSlice(k);
      cv::Mat features = SliceFeatures(Smoothed, k, Mean, Spread);
      auto edit = Edited.find(k);
      if (edit != Edited.end())
      {
        region = edit->second;
        ++EditedSlices;
      }
      else
      {
        region = ClassifySlice(k, features, previous, previousFeatures);
        ++ClassifiedSlices;
      }
      if (cv::countNonZero(region) * PixelArea < Settings.MinimumSliceArea)
      {
        break;
      }
      Store(k, region);
      FirstSlice = std::min(FirstSlice, k);
      LastSlice = std::max(LastSlice, k);
      previous = region;
      previousFeatures = features;
      sliceDone();
    }
  }

  /// Edited slices beyond where propagation stopped still count: they are the user's word.
  void KeepEditsBeyond()
  {
    for (const auto& edit : Edited)
    {
      if (edit.first < FirstSlice || edit.first > LastSlice)
      {
        Store(edit.first, edit.second);
        ++EditedSlices;
        FirstSlice = std::min(FirstSlice, edit.first);
        LastSlice = std::max(LastSlice, edit.first);
      }
    }
  }

  /// The edited slices as the user drew them, over whatever the clean-up made of them.
  void RestoreEdits()
  {
    for (const auto& edit : Edited)
    {
      Store(edit.first, edit.second);
    }
  }

  const PropagationSettings& Settings;
  Scalar Smoothed;
  const Grid& G;
  Mask Result;
  int FirstSlice = -1, LastSlice = -1, ClassifiedSlices = 0, EditedSlices = 0;

private:
  /// In-plane smoothing only, of the slices propagation reaches, when it reaches them.
  void SmoothSlice(int k)
  {
    if (IsSmoothed[k])
    {
      return;
    }
    IsSmoothed[k] = 1;
    Grid planar = Smoothed.G;
    planar.Dims[2] = 1;
    Scalar one(planar);
    const auto first = Smoothed.V.begin() + Smoothed.G.SliceSize() * k;
    std::copy(first, first + Smoothed.G.SliceSize(), one.V.begin());
    one = ra::seg::Smooth(one, Settings.SmoothingSigma);
    std::copy(one.V.begin(), one.V.end(), first);
  }

  void Store(int k, const cv::Mat& region)
  {
    std::copy(region.datastart, region.dataend, Result.V.begin() + G.SliceSize() * k);
  }

  /// The pixels of slice \a k within the organ's intensity window.
  cv::Mat Windowed(int k)
  {
    cv::Mat intensity(G.Dims[1], G.Dims[0], CV_32F, Smoothed.V.data() + G.SliceSize() * k);
    cv::Mat inside =
      (intensity >= Settings.LowerIntensity) & (intensity <= Settings.UpperIntensity);
    return inside / 255;
  }

  /// An SVM on \a training, or null when it has too few positives or no negatives.
  cv::Ptr<cv::ml::SVM> Train(const SampleSet& training) const
  {
    const int positives =
      static_cast<int>(std::count(training.Labels.begin(), training.Labels.end(), 1));
    if (positives < 3 || positives == static_cast<int>(training.Labels.size()))
    {
      return nullptr;
    }
    auto svm = cv::ml::SVM::create();
    svm->setType(cv::ml::SVM::C_SVC);
    svm->setKernel(cv::ml::SVM::RBF);
    svm->setC(Settings.SVMC);
    svm->setGamma(Settings.SVMGamma);
    svm->setTermCriteria(
      cv::TermCriteria(cv::TermCriteria::MAX_ITER + cv::TermCriteria::EPS, 2000, 1e-4));
    svm->train(cv::ml::TrainData::create(
      training.Samples, cv::ml::ROW_SAMPLE, cv::Mat(training.Labels, true)));
    return svm;
  }

  static cv::Mat Classify(const cv::Ptr<cv::ml::SVM>& svm,
    const cv::Mat& features,
    const cv::Mat& zone)
  {
    return svm ? Predict(*svm, features, zone) : cv::Mat(cv::Mat::zeros(zone.size(), CV_8U));
  }

  /// Drops the parts of a slice's region that the seed slice's classifier mostly calls
  /// background: propagation has drifted there into a neighbour that looks like the organ's
  /// edge (a wall muscle, a vessel leaving it), which each slice's own classifier, trained on
  /// the slice before, has learnt to accept.
  cv::Mat AgreeingWithSeed(const cv::Mat& region, const cv::Mat& features) const
  {
    if (!SeedModel || Settings.MinimumSeedAgreement <= 0 || cv::countNonZero(region) == 0)
    {
      return region;
    }
    return PartsWhere(region,
      Predict(*SeedModel, features, region),
      [&](int size, int agreeing) { return agreeing >= Settings.MinimumSeedAgreement * size; });
  }

  /// Opened (where that keeps some of \a reference), the parts overlapping \a reference,
  /// closed, and its holes filled.
  cv::Mat CleanUp(cv::Mat region, const cv::Mat& reference) const
  {
    if (cv::countNonZero(region) == 0)
    {
      return region;
    }
    cv::Mat opened;
    cv::morphologyEx(region, opened, cv::MORPH_OPEN, Ball(Pixel, G));
    if (cv::countNonZero(opened & reference) > 0)
    {
      region = opened;
    }
    region = PartsOverlapping(region, reference);
    cv::morphologyEx(region, region, cv::MORPH_CLOSE, Ball(Pixel, G));
    FillSliceHoles(region);
    return region;
  }

  /// Slice \a k classified from the \a previous slice's region: this slice's samples (the
  /// projection's likely inside and outside) and the previous slice's, whose labels are its
  /// result. The previous slice's negatives lie as far out as this slice's: right at its
  /// boundary they would teach its errors to every slice after.
  cv::Mat ClassifySlice(int k,
    const cv::Mat& features,
    const cv::Mat& previous,
    const cv::Mat& previousFeatures)
  {
    const int limit = Settings.MaximumSamplesPerClass;
    const cv::Mat grown = Grow(previous, Shift, G);
    const cv::Mat inner = Shrink(previous, Shift, G);
    const cv::Mat ring = Grow(previous, Shift + Band, G) & ~grown;
    SampleSet training = SamplesOf(features, inner, ring, limit / 2);
    const cv::Mat previousRing = Grow(previous, Shift + Band, G) & ~Grow(previous, Shift, G);
    SampleSet earlier = SamplesOf(previousFeatures, previous, previousRing, limit / 2);
    if (!earlier.Samples.empty())
    {
      training.Samples.push_back(earlier.Samples);
      training.Labels.insert(training.Labels.end(), earlier.Labels.begin(), earlier.Labels.end());
    }
    const cv::Ptr<cv::ml::SVM> svm = Train(training);
    if (!SeedModel)
    {
      SeedModel = svm;
    }
    return AgreeingWithSeed(
      CleanUp(Classify(svm, features, grown) & Windowed(k), previous), features);
  }

  std::map<int, cv::Mat> Edited;
  std::vector<char> IsSmoothed;
  const double Shift, Band, Pixel, PixelArea;
  double Mean = 0, Spread = 0;
  /// The seed slice's classifier: the organ as the start showed it, before any drift. (When
  /// the user drew the seed slice, the first classifier trained from the drawing.)
  cv::Ptr<cv::ml::SVM> SeedModel;
  cv::Mat Features0, SeedRegion;
};
} // namespace

vtkRAPropagationLearningSegmentation::vtkRAPropagationLearningSegmentation()
{
  this->SmoothingSigma = 1.0;
  this->SetNumberOfInputPorts(3);
  this->SetNumberOfOutputPorts(2);
}

void vtkRAPropagationLearningSegmentation::SetInitialSegmentationConnection(vtkAlgorithmOutput* o)
{
  this->SetInputConnection(1, o);
}

void vtkRAPropagationLearningSegmentation::SetInitialSegmentationData(vtkImageData* labels)
{
  this->SetInputData(1, labels);
}

void vtkRAPropagationLearningSegmentation::SetEditedContoursConnection(vtkAlgorithmOutput* o)
{
  this->SetInputConnection(2, o);
}

void vtkRAPropagationLearningSegmentation::SetEditedContoursData(vtkPolyData* contours)
{
  this->SetInputData(2, contours);
}

void vtkRAPropagationLearningSegmentation::SetPreset(vtkRAOrganPreset* preset)
{
  this->Superclass::SetPreset(preset);
  if (!preset)
  {
    return;
  }
  this->SetMaximumWallTilt(preset->GetMaximumWallTilt());
}

int vtkRAPropagationLearningSegmentation::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 2)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
    return 1;
  }
  return this->Superclass::FillInputPortInformation(port, info);
}

int vtkRAPropagationLearningSegmentation::RequestData(vtkInformation*,
  vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  using namespace ra::seg;
  vtkImageData* ct = vtkImageData::GetData(inputVector[0]);
  vtkImageData* initial = vtkImageData::GetData(inputVector[1]);
  vtkPolyData* edits = vtkPolyData::GetData(inputVector[2]);
  vtkImageData* output = vtkImageData::GetData(outputVector, 0);
  vtkPolyData* contoursOut = vtkPolyData::GetData(outputVector, 1);
  this->FirstSlice = this->LastSlice = -1;
  this->ClassifiedSlices = this->EditedSlices = 0;
  this->SegmentedVolume = 0;

  Index3 seed;
  const std::string problem = CheckCTAndSeed(ct, this->SeedPoint, seed);
  if (!problem.empty())
  {
    vtkErrorMacro("Cannot segment: " << problem << ".");
    return 0;
  }
  int dims[3], initialDims[3];
  ct->GetDimensions(dims);
  initial->GetDimensions(initialDims);
  if (!std::equal(dims, dims + 3, initialDims))
  {
    vtkErrorMacro("The initial segmentation's grid (" << initialDims[0] << " x " << initialDims[1]
                                                      << " x " << initialDims[2]
                                                      << ") is not the CT's.");
    return 0;
  }
  const PropagationSettings settings{ this->SmoothingSigma,
    this->LowerIntensity,
    this->UpperIntensity,
    this->MaximumBoundaryShift,
    this->MaximumWallTilt,
    this->MinimumSliceArea,
    this->MaximumSamplesPerClass,
    this->SVMC,
    this->SVMGamma,
    this->MinimumSeedAgreement };

  // Edited slices: the contours' interiors, per slice.
  std::map<int, cv::Mat> edited;
  if (edits && edits->GetNumberOfCells() > 0)
  {
    std::map<int, std::vector<std::uint8_t>> slices;
    const std::string problem = RasterizeContours(edits, ct, slices);
    if (!problem.empty())
    {
      vtkErrorMacro("Edited contours: " << problem << ".");
      return 0;
    }
    for (auto& slice : slices)
    {
      edited[slice.first] = cv::Mat(dims[1], dims[0], CV_8U, slice.second.data()).clone();
    }
  }
  Propagation propagation(ct, settings, edited);
  const Grid& g = propagation.G;
  Mask start(g, 0);
  {
    const Scalar values = FromImage(initial);
    for (std::size_t n = 0; n < start.V.size(); ++n)
    {
      start.V[n] = values.V[n] != 0 ? 1 : 0;
    }
  }

  const int k0 = seed[2];
  const cv::Mat region0 = SeedSliceRegion(start, seed, edited);
  const double pixelArea = g.Spacing[0] * g.Spacing[1];
  if (cv::countNonZero(region0) * pixelArea < this->MinimumSliceArea)
  {
    vtkErrorMacro("Cannot segment: the initial segmentation has "
      << cv::countNonZero(region0) * pixelArea << " mm2 of organ on the seed's slice " << k0
      << " (at least " << this->MinimumSliceArea << " needed): is the seed inside the organ?");
    return 0;
  }
  propagation.MeasureOrgan(k0, region0);
  propagation.SeedSlice(k0, region0);
  int done = 1;
  for (int direction : { +1, -1 })
  {
    propagation.Propagate(k0,
      direction,
      [&]() { this->UpdateProgress(std::min(0.95, ++done / static_cast<double>(dims[2]))); });
  }
  propagation.KeepEditsBeyond();

  Mask& result = propagation.Result;
  // The classified regions, cleaned up in the smoothed slices, leave out the voxels the organ
  // half fills at its edge; edited slices stay as the user drew them.
  AddPartialVolumeBoundary(
    ct, result, static_cast<float>(this->LowerIntensity), static_cast<float>(this->UpperIntensity));
  // Each slice was decided on its own: across slices its boundary steps by up to a voxel's
  // jitter, which a Gaussian of one voxel evens out.
  if (this->SmoothAcrossSlices)
  {
    result = SmoothByOneVoxel(result);
  }
  propagation.RestoreEdits();
  this->FirstSlice = propagation.FirstSlice;
  this->LastSlice = propagation.LastSlice;
  this->ClassifiedSlices = propagation.ClassifiedSlices;
  this->EditedSlices = propagation.EditedSlices;
  this->SegmentedVolume = Count(result) * g.VoxelVolume() / 1000.0;
  ToImage(result, ct, output);

  vtkNew<vtkRALabelMapToContours> contours;
  contours->SetInputData(output);
  contours->SetLabel(1);
  contours->Update();
  contoursOut->ShallowCopy(contours->GetOutput());
  this->UpdateProgress(1.0);
  return 1;
}

void vtkRAPropagationLearningSegmentation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "SeedPoint: " << this->SeedPoint[0] << " " << this->SeedPoint[1] << " "
     << this->SeedPoint[2] << "\n";
  os << indent << "MaximumBoundaryShift: " << this->MaximumBoundaryShift << "\n";
  os << indent << "MaximumWallTilt: " << this->MaximumWallTilt << "\n";
  os << indent << "MinimumSliceArea: " << this->MinimumSliceArea << "\n";
  os << indent << "MaximumSamplesPerClass: " << this->MaximumSamplesPerClass << "\n";
  os << indent << "SVMC: " << this->SVMC << "\n";
  os << indent << "SVMGamma: " << this->SVMGamma << "\n";
  os << indent << "SmoothAcrossSlices: " << this->SmoothAcrossSlices << "\n";
  os << indent << "MinimumSeedAgreement: " << this->MinimumSeedAgreement << "\n";
  os << indent << "FirstSlice: " << this->FirstSlice << "\n";
  os << indent << "LastSlice: " << this->LastSlice << "\n";
  os << indent << "ClassifiedSlices: " << this->ClassifiedSlices << "\n";
  os << indent << "EditedSlices: " << this->EditedSlices << "\n";
}

// Segmentation on the built-in phantom (no data needed): presets, both methods, edited slices and
// every bad input.
#include "RASegmentationChecks.h"
#include "RASegmentationRuns.h"
#include "RATestSupport.h"

#include "vtkCellArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkImageShiftScale.h"
#include "vtkIntArray.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkRAAbdominalPhantomSource.h"
#include "vtkRAContoursToLabelMap.h"
#include "vtkRAMeshQuality.h"

#include <gtest/gtest.h>

#include <random>

namespace
{
struct Phantom
{
  vtkSmartPointer<vtkImageData> CT, Labels;
};

/// A coarse phantom (3 mm voxels) keeps the tests quick.
Phantom MakePhantom(int slices = 40)
{
  vtkNew<vtkRAAbdominalPhantomSource> source;
  source->SetDimensions(128, 128);
  source->SetPixelSpacing(3.0);
  source->SetSliceSpacing(3.0);
  source->SetNumberOfSlices(slices);
  source->Update();
  Phantom p;
  p.CT = vtkImageData::SafeDownCast(source->GetOutputDataObject(0));
  p.Labels = vtkImageData::SafeDownCast(source->GetOutputDataObject(1));
  return p;
}

std::array<double, 3> Seed(int label)
{
  std::array<double, 3> seed;
  vtkRAAbdominalPhantomSource::GetOrganSeedPoint(label, seed.data());
  return seed;
}

/// Runs the mixture start at \a seed on \a ct and returns its error messages.
std::string StartErrors(vtkImageData* ct, const std::array<double, 3>& seed)
{
  vtkNew<vtkRAOrganPreset> preset;
  preset->Load("liver");
  vtkNew<vtkRAMixtureOfGaussiansSegmentation> start;
  vtkNew<ratest::MessageLog> log;
  log->Watch(start);
  start->SetInputData(ct);
  start->SetPreset(preset);
  start->SetSeedPoint(seed.data());
  start->Update();
  return log->AllErrors();
}
}

TEST(Segmentation, PresetsComeFromTheTable)
{
  vtkNew<vtkRAOrganPreset> preset;
  EXPECT_TRUE(preset->Load("Liver"));
  EXPECT_STREQ(preset->GetMethod(), "deformation");
  EXPECT_LT(preset->GetLowerIntensity(), preset->GetUpperIntensity());
  EXPECT_TRUE(preset->Load("gallbladder"));
  EXPECT_STREQ(preset->GetMethod(), "propagation");
  EXPECT_FALSE(preset->Load("pancreas")); // no row of its own: the generic one
  EXPECT_STREQ(preset->GetName(), "pancreas");
  EXPECT_STREQ(preset->GetMethod(), "propagation");
  vtkNew<ratest::MessageLog> log;
  preset->AddObserver(vtkCommand::ErrorEvent, log);
  EXPECT_FALSE(preset->LoadFromJSON("{ not json", "liver"));
  EXPECT_FALSE(preset->LoadFromJSON(R"({"liver": {"intensity_window": [100, 0]}})", "liver"));
  EXPECT_EQ(log->Errors.size(), 2u);
  // The wall tilt is optional (60 degrees) and must lie strictly between 0 and 90.
  EXPECT_TRUE(preset->Load("liver"));
  EXPECT_EQ(preset->GetMaximumWallTilt(), 80.0);
  EXPECT_TRUE(preset->Load("gallbladder"));
  EXPECT_EQ(preset->GetMaximumWallTilt(), 60.0);
  const char* const tilted = R"({"x": {"intensity_window": [0, 100], "expected_volume_ml": [1, 2],
    "smoothing_sigma_mm": 1, "sampling_radius_mm": 10, "opening_radius_mm": 1,
    "closing_radius_mm": 1, "method": "propagation", "maximum_wall_tilt_deg": 95}})";
  EXPECT_FALSE(preset->LoadFromJSON(tilted, "x"));
  EXPECT_EQ(log->Errors.size(), 3u);
  EXPECT_NE(log->Errors.back().find("maximum_wall_tilt_deg"), std::string::npos);
}

TEST(Segmentation, PhantomOrgansByEitherMethod)
{
  const Phantom p = MakePhantom();
  struct Case
  {
    int Label;
    const char* Organ;
    const char* Method;
    double MinimumDice; ///< a margin below today's figure
  };
  // The liver by deformation was 0.949 before its targets moved to the halfway edge (0.984).
  for (const Case c : { Case{ vtkRAAbdominalPhantomSource::Liver, "liver", "deformation", 0.97 },
         Case{ vtkRAAbdominalPhantomSource::Liver, "liver", "propagation", 0.97 },
         Case{ vtkRAAbdominalPhantomSource::Gallbladder, "gallbladder", "propagation", 0.93 } })
  {
    const ratest::Segmented s = ratest::Segment(p.CT, c.Organ, c.Method, Seed(c.Label));
    const double dice = ratest::Dice(s.Labels, ratest::LabelOnly(p.Labels, c.Label));
    std::cout << c.Organ << " by " << c.Method << ": Dice " << dice << "\n";
    EXPECT_GE(dice, c.MinimumDice) << c.Organ << " " << c.Method;
    if (s.Surface)
    {
      vtkNew<vtkRAMeshQuality> quality;
      quality->SetInputData(s.Surface);
      quality->Update();
      EXPECT_TRUE(quality->GetWatertight());
      EXPECT_EQ(quality->GetSelfIntersections(), 0);
    }
  }
}

// A noise-free ball of 18 mm: its smoothed edge leaves the organ's narrow band two sigmas
// inside the ball, so a deformation stopping at the band's edge came out 4.5 mm too small
// (13.5 mm before the halfway rule). It stops halfway between the ball's level and the fat's
// instead: on the ball's surface, less the blur's shrinking of a curved edge (sigma^2 / R,
// 0.2 mm). A soft membrane, so the test sees the edge rule, not the stiff default's hold on the
// start's flat caps (17.0 mm at the default stiffness).
TEST(Segmentation, DeformationFindsTheEdgeOfABlurredStep)
{
  const int n = 64;
  const double spacing = 1.5, centre = 0.5 * (n - 1) * spacing, radius = 18;
  vtkNew<vtkImageData> ct, start;
  for (vtkImageData* image : { ct.GetPointer(), start.GetPointer() })
  {
    image->SetDimensions(n, n, n);
    image->SetSpacing(spacing, spacing, spacing);
  }
  ct->AllocateScalars(VTK_SHORT, 1);
  start->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  vtkNew<vtkImageData> ball;
  ball->DeepCopy(start);
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
      {
        const double d = std::sqrt(std::pow(i * spacing - centre, 2) +
          std::pow(j * spacing - centre, 2) + std::pow(k * spacing - centre, 2));
        ct->SetScalarComponentFromDouble(i, j, k, 0, d <= radius ? 60 : d <= 44 ? -100 : -1000);
        start->SetScalarComponentFromDouble(i, j, k, 0, d <= radius - 4 ? 1 : 0);
        ball->SetScalarComponentFromDouble(i, j, k, 0, d <= radius ? 1 : 0);
      }
  vtkNew<vtkRAFlippingFreeDeformationSegmentation> deformation;
  deformation->SetInputData(ct);
  deformation->SetInitialSegmentationData(start);
  deformation->SetSmoothingSigma(2.0);
  deformation->SetStiffness(4.0);
  deformation->Update();
  const double dice = ratest::Dice(deformation->GetOutput(), ball);
  vtkPolyData* surface = deformation->GetSurfaceOutput();
  double mean = 0;
  for (vtkIdType p = 0; p < surface->GetNumberOfPoints(); ++p)
  {
    double x[3];
    surface->GetPoint(p, x);
    mean += std::sqrt(std::pow(x[0] - centre, 2) + std::pow(x[1] - centre, 2) +
              std::pow(x[2] - centre, 2)) /
      surface->GetNumberOfPoints();
  }
  std::cout << "ball: Dice " << dice << ", mean radius " << mean << " mm (true " << radius << ")\n";
  EXPECT_NEAR(mean, radius, 0.5);
  EXPECT_GE(dice, 0.97);
}

// A ball of organ-like tissue (50 HU) in fat, touched along its side by a tube of muscle-like
// tissue (30 HU) that runs through the whole volume, in noise of 12 HU. Each slice's classifier
// learns from the slice before, so once the ball ends, the tube, joined to the ball's last
// slices, passes for organ: without the seed slice's model propagation ran down the tube to both
// ends of the volume. The seed slice's model, trained where the tube is muscle beside organ,
// stops it at the ball's poles.
TEST(Segmentation, PropagationDoesNotDriftIntoATouchingTube)
{
  const int n[3] = { 80, 80, 60 };
  const double spacing = 3, radius = 15, tubeRadius = 4;
  vtkNew<vtkImageData> ct, ball;
  for (vtkImageData* image : { ct.GetPointer(), ball.GetPointer() })
  {
    image->SetDimensions(n[0], n[1], n[2]);
    image->SetSpacing(spacing, spacing, spacing);
  }
  ct->AllocateScalars(VTK_SHORT, 1);
  ball->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  std::mt19937 random(1);
  std::normal_distribution<double> noise(0, 12);
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i)
      {
        const bool inBall =
          std::pow(i - 40, 2) + std::pow(j - 40, 2) + std::pow(k - 30, 2) <= radius * radius;
        const bool inTube = std::pow(i - 57, 2) + std::pow(j - 40, 2) <= tubeRadius * tubeRadius;
        const double value = j < 5 ? -1000 : inBall ? 50 : inTube ? 30 : -100;
        ct->SetScalarComponentFromDouble(i, j, k, 0, value + noise(random));
        ball->SetScalarComponentFromDouble(i, j, k, 0, inBall ? 1 : 0);
      }
  const double seed[3] = { 40 * spacing, 40 * spacing, 30 * spacing };
  vtkNew<vtkRAOrganPreset> preset;
  preset->Load("liver");
  vtkNew<vtkRAMixtureOfGaussiansSegmentation> start;
  start->SetInputData(ct);
  start->SetPreset(preset);
  start->SetSeedPoint(seed);
  for (double agreement : { 0.5, 0.0 })
  {
    vtkNew<vtkRAPropagationLearningSegmentation> propagation;
    propagation->SetInputData(ct);
    propagation->SetInitialSegmentationConnection(start->GetOutputPort());
    propagation->SetPreset(preset);
    propagation->SetSeedPoint(seed);
    propagation->SetMinimumSeedAgreement(agreement);
    propagation->Update();
    const double dice = ratest::Dice(propagation->GetOutput(), ball);
    std::cout << "seed agreement " << agreement << ": slices " << propagation->GetFirstSlice()
              << "-" << propagation->GetLastSlice() << " (ball 15-45), Dice " << dice << "\n";
    if (agreement > 0)
    {
      EXPECT_GE(propagation->GetFirstSlice(), 12);
      EXPECT_LE(propagation->GetLastSlice(), 48);
      EXPECT_GE(dice, 0.93);
    }
    else // the drift the check stops, so the case tests it
    {
      EXPECT_TRUE(propagation->GetFirstSlice() < 12 || propagation->GetLastSlice() > 48);
    }
  }
}

TEST(Segmentation, EditedSliceIsKeptAndPropagated)
{
  const Phantom p = MakePhantom();
  const auto seed = Seed(vtkRAAbdominalPhantomSource::Gallbladder);
  // A 12 mm circle on the seed's slice replaces what the classifier would find there.
  double ijk[3];
  p.CT->TransformPhysicalPointToContinuousIndex(seed.data(), ijk);
  const int k = static_cast<int>(std::lround(ijk[2]));
  double onSlice[3];
  p.CT->TransformIndexToPhysicalPoint(
    static_cast<int>(ijk[0]), static_cast<int>(ijk[1]), k, onSlice);
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> lines;
  lines->InsertNextCell(33);
  for (int i = 0; i <= 32; ++i)
  {
    const double a = 2 * vtkMath::Pi() * (i % 32) / 32;
    lines->InsertCellPoint(points->InsertNextPoint(
      onSlice[0] + 12 * std::cos(a), onSlice[1] + 12 * std::sin(a), onSlice[2]));
  }
  vtkNew<vtkPolyData> edits;
  edits->SetPoints(points);
  edits->SetLines(lines);

  vtkNew<vtkRAOrganPreset> preset;
  preset->Load("gallbladder");
  vtkNew<vtkRAMixtureOfGaussiansSegmentation> start;
  start->SetInputData(p.CT);
  start->SetPreset(preset);
  start->SetSeedPoint(seed.data());
  vtkNew<vtkRAPropagationLearningSegmentation> propagation;
  propagation->SetInputData(p.CT);
  propagation->SetInitialSegmentationConnection(start->GetOutputPort());
  propagation->SetEditedContoursData(edits);
  propagation->SetPreset(preset);
  propagation->SetSeedPoint(seed.data());
  propagation->Update();
  EXPECT_EQ(propagation->GetEditedSlices(), 1);
  EXPECT_GT(propagation->GetLastSlice(), propagation->GetFirstSlice()); // it propagated on
  int dims[3];
  propagation->GetOutput()->GetDimensions(dims);
  vtkDataArray* v = propagation->GetOutput()->GetPointData()->GetScalars();
  double area = 0;
  for (vtkIdType n = 0; n < dims[0] * dims[1]; ++n)
  {
    area += v->GetTuple1(n + static_cast<vtkIdType>(k) * dims[0] * dims[1]) != 0 ? 9.0 : 0.0;
  }
  EXPECT_NEAR(area, vtkMath::Pi() * 144, 0.25 * vtkMath::Pi() * 144);
  // Its contours come out as the second output.
  EXPECT_GT(vtkPolyData::SafeDownCast(propagation->GetOutputDataObject(1))->GetNumberOfLines(), 0);
}

TEST(Segmentation, BadInputsAreClearErrors)
{
  const Phantom p = MakePhantom();
  const auto liver = Seed(vtkRAAbdominalPhantomSource::Liver);
  EXPECT_NE(StartErrors(p.CT, { 0, 0, 5000 }).find("outside the volume"), std::string::npos);
  // Air beside the body, and the spine's bone.
  EXPECT_NE(StartErrors(p.CT, { 0, -180, 0 }).find("air or fat"), std::string::npos);
  EXPECT_NE(StartErrors(p.CT, { 0, 72, 0 }).find("bone"), std::string::npos);
  // An "MR image": no value anywhere near air.
  vtkNew<vtkImageShiftScale> shifted;
  shifted->SetInputData(p.CT);
  shifted->SetShift(1200);
  shifted->Update();
  EXPECT_NE(StartErrors(shifted->GetOutput(), liver).find("MR image"), std::string::npos);
  // One slice.
  const Phantom thin = MakePhantom(2);
  vtkNew<vtkImageData> single;
  single->SetDimensions(128, 128, 1);
  single->SetSpacing(3, 3, 3);
  single->SetOrigin(thin.CT->GetOrigin());
  single->AllocateScalars(VTK_SHORT, 1);
  for (vtkIdType n = 0; n < 128 * 128; ++n)
  {
    single->GetPointData()->GetScalars()->SetTuple1(
      n, thin.CT->GetPointData()->GetScalars()->GetTuple1(n));
  }
  const double onIt[3] = { liver[0], liver[1], thin.CT->GetOrigin()[2] };
  EXPECT_NE(
    StartErrors(single, { onIt[0], onIt[1], onIt[2] }).find("single slice"), std::string::npos);
  // Zero spacing.
  vtkNew<vtkImageData> flat;
  flat->DeepCopy(p.CT);
  flat->SetSpacing(3, 0, 3);
  EXPECT_NE(StartErrors(flat, liver).find("not positive"), std::string::npos);

  // Methods given an empty initial segmentation.
  vtkNew<vtkImageData> empty;
  empty->CopyStructure(p.CT);
  empty->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  empty->GetPointData()->GetScalars()->Fill(0);
  vtkNew<vtkRAFlippingFreeDeformationSegmentation> deformation;
  vtkNew<ratest::MessageLog> log;
  log->Watch(deformation);
  deformation->SetInputData(p.CT);
  deformation->SetInitialSegmentationData(empty);
  deformation->Update();
  EXPECT_NE(log->AllErrors().find("empty"), std::string::npos);
  vtkNew<vtkRAPropagationLearningSegmentation> propagation;
  log->Watch(propagation);
  propagation->SetInputData(p.CT);
  propagation->SetInitialSegmentationData(empty);
  propagation->SetSeedPoint(liver.data());
  propagation->Update();
  EXPECT_NE(log->AllErrors().find("seed's slice"), std::string::npos);
}

TEST(Segmentation, ContoursRewriteTheirSlicesAndClearedSlicesEmpty)
{
  const Phantom p = MakePhantom();
  const int label = vtkRAAbdominalPhantomSource::Gallbladder;
  const auto seed = Seed(label);
  double ijk[3];
  p.Labels->TransformPhysicalPointToContinuousIndex(seed.data(), ijk);
  const int k = static_cast<int>(std::lround(ijk[2]));
  double centre[3];
  p.Labels->TransformIndexToPhysicalPoint(
    static_cast<int>(ijk[0]), static_cast<int>(ijk[1]), k, centre);
  // A 15 mm square on slice k; slice k + 1 cleared.
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> lines;
  lines->InsertNextCell(5);
  const double corners[4][2] = { { -15, -15 }, { 15, -15 }, { 15, 15 }, { -15, 15 } };
  for (int i = 0; i <= 4; ++i)
  {
    lines->InsertCellPoint(points->InsertNextPoint(
      centre[0] + corners[i % 4][0], centre[1] + corners[i % 4][1], centre[2]));
  }
  vtkNew<vtkPolyData> contours;
  contours->SetPoints(points);
  contours->SetLines(lines);
  vtkNew<vtkIntArray> cleared;
  cleared->SetName("ClearedSlices");
  cleared->InsertNextValue(k + 1);
  contours->GetFieldData()->AddArray(cleared);
  vtkNew<vtkRAContoursToLabelMap> writer;
  writer->SetInputData(p.Labels);
  writer->SetContoursData(contours);
  writer->SetLabel(label);
  writer->Update();
  EXPECT_EQ(writer->GetReplacedSlices(), 2);
  int dims[3];
  p.Labels->GetDimensions(dims);
  auto count = [&](vtkImageData* image, int slice)
  {
    vtkDataArray* v = image->GetPointData()->GetScalars();
    int n = 0;
    for (vtkIdType i = 0; i < static_cast<vtkIdType>(dims[0]) * dims[1]; ++i)
    {
      n += v->GetTuple1(i + static_cast<vtkIdType>(slice) * dims[0] * dims[1]) == label;
    }
    return n;
  };
  EXPECT_EQ(count(writer->GetOutput(), k), 100); // 30 mm square of 3 mm voxel centres: 10 x 10
  ASSERT_GT(count(p.Labels, k + 1), 0);
  EXPECT_EQ(count(writer->GetOutput(), k + 1), 0);
  EXPECT_EQ(count(writer->GetOutput(), k - 1), count(p.Labels, k - 1));
}

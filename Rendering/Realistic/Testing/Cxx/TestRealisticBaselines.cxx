// Image regression tests: every shading mode, shadow filter and the maximum-detail preset on a
// real organ mesh (the phantom's liver and gallbladder, reconstructed), against baseline PNGs in
// Testing/Data/Baseline with an explicit threshold. RA_UPDATE_BASELINES=1 rewrites them.
#include "RASurfaceChecks.h"

#include "vtkCamera.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkImageDifference.h"
#include "vtkPNGReader.h"
#include "vtkPNGWriter.h"
#include "vtkPointData.h"
#include "vtkRAAbdominalPhantomSource.h"
#include "vtkRARealisticScene.h"
#include "vtkRASurfaceTexturing.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"

#include "RARenderCapture.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>

namespace
{
struct Mode
{
  const char* Name;
  int Shading;
  bool Texture;
  int Shadows;
};

const Mode Modes[] = {
  { "Gouraud", vtkRARealisticScene::Gouraud, false, vtkRARealisticScene::NoShadows },
  { "Phong", vtkRARealisticScene::Phong, false, vtkRARealisticScene::NoShadows },
  { "Bump", vtkRARealisticScene::Bump, false, vtkRARealisticScene::NoShadows },
  { "HardShadows", vtkRARealisticScene::Phong, false, vtkRARealisticScene::HardShadows },
  { "BoxShadows", vtkRARealisticScene::Phong, false, vtkRARealisticScene::BoxShadows },
  { "JitteredShadows", vtkRARealisticScene::Phong, false, vtkRARealisticScene::JitteredShadows },
  { "MaximumDetail", vtkRARealisticScene::Bump, true, vtkRARealisticScene::JitteredShadows },
  { "GouraudHardShadows", vtkRARealisticScene::Gouraud, false, vtkRARealisticScene::HardShadows },
};

// Explicit threshold on vtkImageDifference's thresholded error (VTK's regression metric).
constexpr double Threshold = 10.0;

class Organs
{
public:
  static const Organs& Get()
  {
    static Organs organs;
    return organs;
  }
  vtkSmartPointer<vtkPolyData> Liver, Gallbladder, Kidney, Aorta;

private:
  Organs()
  {
    vtkNew<vtkRAAbdominalPhantomSource> phantom;
    phantom->SetDimensions(128, 128);
    phantom->SetPixelSpacing(3.0);
    phantom->SetSliceSpacing(3.0);
    phantom->SetNumberOfSlices(40);
    phantom->Update();
    auto* labels = vtkImageData::SafeDownCast(phantom->GetOutputDataObject(1));
    auto organ = [&](int label)
    { return ratest::Reconstruct(ratest::LabelContours(labels, label)).Surface; };
    this->Liver = organ(vtkRAAbdominalPhantomSource::Liver);
    this->Gallbladder = organ(vtkRAAbdominalPhantomSource::Gallbladder);
    this->Kidney = organ(vtkRAAbdominalPhantomSource::RightKidney);
    this->Aorta = organ(vtkRAAbdominalPhantomSource::Aorta);
  }
};

/// The baselines' picture, lit by the default light; \a patient adds the right kidney and the
/// aorta under the liver.
vtkSmartPointer<vtkImageData> Render(const Mode& mode,
  int mapping = vtkRASurfaceTexturing::CHARTS,
  bool patient = false)
{
  vtkNew<vtkRARealisticScene> scene;
  scene->SetTextureMapping(mapping);
  scene->AddOrgan(Organs::Get().Liver, "liver");
  scene->AddOrgan(Organs::Get().Gallbladder, "gallbladder");
  if (patient)
  {
    scene->AddOrgan(Organs::Get().Kidney, "right kidney");
    scene->AddOrgan(Organs::Get().Aorta, "aorta");
  }
  scene->SetShading(mode.Shading);
  scene->SetTexturing(mode.Texture);
  scene->SetShadows(mode.Shadows);
  scene->ResetView();
  auto image = ratest::Capture(scene->GetRenderer(), 320, 240);
  return image;
}

std::string Baseline(const char* name)
{
  return std::string(RA_BASELINE_DIR) + "/TestRealistic" + name + ".png";
}

double Difference(vtkImageData* image, const std::string& baseline)
{
  vtkNew<vtkPNGReader> reader;
  reader->SetFileName(baseline.c_str());
  reader->Update();
  // Per-pixel colour differences up to 10 (of 255 per channel, summed) are rasterisation noise;
  // no shifting or averaging: a missing shadow or bump pattern must show.
  vtkNew<vtkImageDifference> difference;
  difference->SetThreshold(10);
  difference->AllowShiftOff();
  difference->AveragingOff();
  difference->SetInputData(image);
  difference->SetImageConnection(reader->GetOutputPort());
  difference->Update();
  return difference->GetThresholdedError();
}
}

TEST(RealisticBaselines, EveryModeMatchesItsBaseline)
{
  for (const Mode& mode : Modes)
  {
    auto image = Render(mode);
    const std::string baseline = Baseline(mode.Name);
    if (std::getenv("RA_UPDATE_BASELINES"))
    {
      vtkNew<vtkPNGWriter> png;
      png->SetInputData(image);
      png->SetFileName(baseline.c_str());
      png->Write();
    }
    ASSERT_TRUE(std::filesystem::exists(baseline)) << baseline;
    const double error = Difference(image, baseline);
    std::cout << mode.Name << ": thresholded error " << error << " (threshold " << Threshold
              << ")\n";
    EXPECT_LE(error, Threshold) << mode.Name;
  }
}

TEST(RealisticBaselines, ChartsAreToldFromTheOrthographicProjection)
{
  // The paper's projection streaks the bump pattern down the liver's sides: far from the
  // charts' baselines wherever the normal map or the texture shows.
  for (const Mode& mode : { Modes[2], Modes[6] })
  {
    auto image = Render(mode, vtkRASurfaceTexturing::ORTHOGRAPHIC);
    const double error = Difference(image, Baseline(mode.Name));
    std::cout << mode.Name << ", orthographic against charts: " << error << "\n";
    EXPECT_GT(error, Threshold) << mode.Name;
  }
}

/// Share of pixels whose grey level (mean of R, G, B) differs by more than \a by.
double ShareDiffering(vtkImageData* a, vtkImageData* b, double by)
{
  vtkDataArray* pa = a->GetPointData()->GetScalars();
  vtkDataArray* pb = b->GetPointData()->GetScalars();
  long long differ = 0;
  for (vtkIdType i = 0; i < pa->GetNumberOfTuples(); ++i)
  {
    double ga = 0, gb = 0;
    for (int c = 0; c < 3; ++c)
    {
      ga += pa->GetComponent(i, c) / 3;
      gb += pb->GetComponent(i, c) / 3;
    }
    differ += std::abs(ga - gb) > by;
  }
  return static_cast<double>(differ) / pa->GetNumberOfTuples();
}

TEST(RealisticBaselines, TheDefaultLightShowsTheShadows)
{
  // With the light where ResetView puts it, the liver's shadow falls on the organs under it where
  // the viewer sees it, and the soft filters soften its edge visibly.
  const auto none = Render(Modes[1], vtkRASurfaceTexturing::CHARTS, true);
  const auto hard = Render(Modes[3], vtkRASurfaceTexturing::CHARTS, true);
  const auto jittered = Render(Modes[5], vtkRASurfaceTexturing::CHARTS, true);
  const double shadowed = ShareDiffering(none, hard, 20);
  const double softened = ShareDiffering(hard, jittered, 4);
  std::cout << "Default light: " << 100 * shadowed << "% of the picture in shadow, "
            << 100 * softened << "% softened by the jittered filter\n";
  // A light beside the eye casts 0.6% (by 20 grey levels); the jittered filter changes the hard
  // shadow's edge by 4 levels or more on 0.6% of the picture.
  EXPECT_GT(shadowed, 0.009);
  EXPECT_GT(softened, 0.003);
}

TEST(RealisticBaselines, ModesAreToldApart)
{
  // The comparison can fail: each mode's picture is far from the other modes' baselines.
  const Mode& phong = Modes[1];
  auto image = Render(phong);
  for (const char* other : { "Gouraud", "Bump", "HardShadows", "MaximumDetail" })
  {
    const double error = Difference(image, Baseline(other));
    std::cout << "Phong against " << other << ": " << error << "\n";
    EXPECT_GT(error, Threshold) << other;
  }
}

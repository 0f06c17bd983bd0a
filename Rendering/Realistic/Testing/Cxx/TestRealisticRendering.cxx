// The shading modes rendered (OpenGL under Xvfb): non-image assertions on what each mode is for.
#include "vtkCamera.h"
#include "vtkCubeSource.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkLight.h"
#include "vtkPNGWriter.h"
#include "vtkPointData.h"
#include "vtkRARealisticScene.h"
#include "vtkRAShadowMapPass.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkSphereSource.h"
#include "vtkTriangleFilter.h"

#include "RARenderCapture.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>

namespace
{
/// A plain black background, so that the organ's pixels are told from it by luminance.
void BlackBackground(vtkRARealisticScene* scene)
{
  scene->GetRenderer()->GradientBackgroundOff();
  scene->GetRenderer()->SetBackground(0, 0, 0);
}

/// Renders a sphere "liver" with \a shading and returns the luminance image.
vtkSmartPointer<vtkImageData> Render(int shading, bool texture)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetRadius(60);
  sphere->SetThetaResolution(48);
  sphere->SetPhiResolution(32);
  sphere->Update();
  vtkNew<vtkRARealisticScene> scene;
  scene->AddOrgan(sphere->GetOutput(), "liver");
  scene->SetShading(shading);
  scene->SetTexturing(texture);
  scene->ResetView();
  BlackBackground(scene);
  auto image = ratest::Capture(scene->GetRenderer(), 300, 300);
  return image;
}

double Luminance(vtkDataArray* v, vtkIdType i)
{
  return 0.2126 * v->GetComponent(i, 0) + 0.7152 * v->GetComponent(i, 1) +
    0.0722 * v->GetComponent(i, 2);
}

/// Mean |Laplacian| of the luminance over the object's pixels (not the background or its rim):
/// the high-frequency detail of the shading.
double Detail(vtkImageData* image)
{
  int dims[3];
  image->GetDimensions(dims);
  vtkDataArray* v = image->GetPointData()->GetScalars();
  double sum = 0;
  int count = 0;
  for (int j = 2; j < dims[1] - 2; ++j)
  {
    for (int i = 2; i < dims[0] - 2; ++i)
    {
      bool inside = true;
      for (int dj = -2; dj <= 2 && inside; ++dj)
        for (int di = -2; di <= 2 && inside; ++di)
          inside = Luminance(v, (i + di) + dims[0] * (j + dj)) > 2;
      if (!inside)
      {
        continue;
      }
      const vtkIdType c = i + static_cast<vtkIdType>(dims[0]) * j;
      sum += std::abs(4 * Luminance(v, c) - Luminance(v, c - 1) - Luminance(v, c + 1) -
        Luminance(v, c - dims[0]) - Luminance(v, c + dims[0]));
      ++count;
    }
  }
  return count ? sum / count : 0;
}

double Brightest(vtkImageData* image)
{
  vtkDataArray* v = image->GetPointData()->GetScalars();
  double most = 0;
  for (vtkIdType i = 0; i < v->GetNumberOfTuples(); ++i)
  {
    most = std::max(most, Luminance(v, i));
  }
  return most;
}
}

TEST(RealisticRendering, BumpAddsDetailThatPhongLacks)
{
  auto phong = Render(vtkRARealisticScene::Phong, false);
  auto bump = Render(vtkRARealisticScene::Bump, false);
  const double p = Detail(phong), b = Detail(bump);
  std::cout << "mean |Laplacian| of luminance: Phong " << p << ", bump " << b << "\n";
  EXPECT_GT(b, 2 * p + 0.5);
}

TEST(RealisticRendering, GouraudAndPhongDiffer)
{
  auto gouraud = Render(vtkRARealisticScene::Gouraud, false);
  auto phong = Render(vtkRARealisticScene::Phong, false);
  // Both lit (not black), and not the same picture: the specular highlight is evaluated at the
  // vertices in one and per pixel in the other.
  EXPECT_GT(Brightest(gouraud), 60);
  EXPECT_GT(Brightest(phong), 60);
  vtkDataArray* g = gouraud->GetPointData()->GetScalars();
  vtkDataArray* h = phong->GetPointData()->GetScalars();
  double difference = 0;
  for (vtkIdType i = 0; i < g->GetNumberOfTuples(); ++i)
  {
    difference += std::abs(Luminance(g, i) - Luminance(h, i));
  }
  EXPECT_GT(difference / g->GetNumberOfTuples(), 0.2);
}

TEST(RealisticRendering, LightMovesTheShading)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetRadius(60);
  sphere->Update();
  vtkNew<vtkRARealisticScene> scene;
  scene->AddOrgan(sphere->GetOutput(), "generic");
  scene->ResetView();
  double before[3], after[3];
  scene->GetLight()->GetPosition(before);
  scene->MoveLight(90, 0, 0.5);
  scene->GetLight()->GetPosition(after);
  const double rBefore = std::hypot(before[0], before[1], before[2]);
  const double rAfter = std::hypot(after[0], after[1], after[2]);
  EXPECT_NEAR(rAfter, 0.5 * rBefore, 1e-6 * rBefore);
  EXPECT_NEAR(before[2], 2 * after[2], 1e-6 * rBefore); // same elevation angle, half the distance
}

namespace
{
/// A ball hovering over a slab, lit from straight above: the slab's middle lies in the ball's
/// shadow. Returns the luminance image seen from the front-top.
vtkSmartPointer<vtkImageData> ShadowScene(int filter, int shading = vtkRARealisticScene::Phong)
{
  vtkNew<vtkSphereSource> ball;
  ball->SetRadius(30);
  ball->SetCenter(0, 0, 80);
  ball->SetThetaResolution(48);
  ball->SetPhiResolution(32);
  ball->Update();
  vtkNew<vtkCubeSource> slab;
  slab->SetBounds(-150, 150, -150, 150, -10, 0);
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputConnection(slab->GetOutputPort());
  triangles->Update();
  vtkNew<vtkRARealisticScene> scene;
  scene->AddOrgan(ball->GetOutput(), "generic");
  scene->AddOrgan(triangles->GetOutput(), "generic");
  scene->SetTexturing(false);
  scene->SetShading(shading);
  scene->ResetView();
  BlackBackground(scene);
  vtkCamera* camera = scene->GetRenderer()->GetActiveCamera();
  camera->SetFocalPoint(0, 0, 0);
  camera->SetPosition(0, -500, 600);
  camera->SetViewUp(0, 0, 1);
  scene->GetRenderer()->ResetCameraClippingRange();
  scene->SetLightPosition(0, 0, 600);
  scene->SetShadows(filter);
  scene->GetShadowPass()->SetFilterRadius(4);
  auto image = ratest::Capture(scene->GetRenderer(), 400, 400);
  if (const char* dump = getenv("RA_DUMP"))
  {
    vtkNew<vtkPNGWriter> png;
    png->SetInputData(image);
    png->SetFileName((std::string(dump) + std::to_string(filter) + ".png").c_str());
    png->Write();
  }
  return image;
}

/// Luminance of the pixel where world point \a p appears (same camera as ShadowScene).
double At(vtkImageData* image, int i, int j)
{
  int dims[3];
  image->GetDimensions(dims);
  return Luminance(image->GetPointData()->GetScalars(), i + static_cast<vtkIdType>(dims[0]) * j);
}

/// Along the image's middle column, from bottom to top: the luminance profile.
std::vector<double> Column(vtkImageData* image)
{
  int dims[3];
  image->GetDimensions(dims);
  std::vector<double> profile;
  for (int j = 0; j < dims[1]; ++j)
  {
    profile.push_back(At(image, dims[0] / 2, j));
  }
  return profile;
}
}

TEST(RealisticRendering, ShadowedPointIsDarker)
{
  for (int shading : { vtkRARealisticScene::Phong, vtkRARealisticScene::Gouraud })
  {
    auto lit = ShadowScene(vtkRARealisticScene::NoShadows, shading);
    for (int filter : { vtkRARealisticScene::HardShadows,
           vtkRARealisticScene::BoxShadows,
           vtkRARealisticScene::JitteredShadows })
    {
      auto shadowed = ShadowScene(filter, shading);
      // The slab point straight below the ball, and one far from its shadow (the slab's front).
      const std::vector<double> with = Column(shadowed), without = Column(lit);
      // The pixel the shadow darkens most, relative to its unshadowed luminance.
      double ratio = 1, darkest = 0, darkestWithout = 0;
      for (std::size_t j = 0; j < with.size(); ++j)
      {
        if (without[j] > 20 && with[j] / without[j] < ratio)
        {
          ratio = with[j] / without[j];
          darkest = with[j];
          darkestWithout = without[j];
        }
      }
      std::cout << "shading " << shading << ", filter " << filter << ": most shadowed slab pixel "
                << darkest << " (" << darkestWithout << " without shadows)\n";
      EXPECT_LT(ratio, 0.5) << shading << " " << filter;
      // Away from the shadow (the slab's near edge, bottom rows) nothing changes much.
      EXPECT_NEAR(with[60], without[60], 0.1 * without[60] + 2) << shading << " " << filter;
    }
  }
}

TEST(RealisticRendering, JitteredPenumbraIsWiderThanHard)
{
  auto count = [](const std::vector<double>& p)
  {
    // Pixels between the shadow's and the lit slab's luminance along the column: the penumbra.
    double lo = 1e9, hi = 0;
    for (double v : p)
    {
      if (v > 2)
      {
        lo = std::min(lo, v);
        hi = std::max(hi, v);
      }
    }
    int n = 0;
    for (double v : p)
    {
      n += v > lo + 0.2 * (hi - lo) && v < lo + 0.8 * (hi - lo);
    }
    return n;
  };
  const int hard = count(Column(ShadowScene(vtkRARealisticScene::HardShadows)));
  const int box = count(Column(ShadowScene(vtkRARealisticScene::BoxShadows)));
  const int jittered = count(Column(ShadowScene(vtkRARealisticScene::JitteredShadows)));
  std::cout << "penumbra pixels along the column: hard " << hard << ", box " << box << ", jittered "
            << jittered << "\n";
  EXPECT_GT(jittered, hard);
  EXPECT_GT(box, hard);
}

TEST(RealisticRendering, ConvexOrganCastsNoShadowOnItselfInAWideWindow)
{
  // A ball cannot shadow itself: with the light near the camera every pixel the light reaches
  // stays as bright with shadows on. VTK 9.1's baker rendered the light's view at the window's
  // aspect ratio while the lookup assumed a square map, which darkened bands of lit surface in
  // any window that is not square, and a texture multiplied the baked depths by its colour,
  // which put textured organs all in shadow (vtkRAShadowMapBakerPass).
  vtkNew<vtkSphereSource> ball;
  ball->SetRadius(60);
  ball->SetThetaResolution(64);
  ball->SetPhiResolution(48);
  ball->Update();
  struct Mode
  {
    int Filter, Shading;
    bool Texture;
  };
  for (const Mode& mode :
    { Mode{ vtkRARealisticScene::HardShadows, vtkRARealisticScene::Phong, false },
      Mode{ vtkRARealisticScene::JitteredShadows, vtkRARealisticScene::Phong, true },
      Mode{ vtkRARealisticScene::JitteredShadows, vtkRARealisticScene::Bump, true } })
  {
    const int filter = mode.Filter;
    for (const std::array<int, 2>& size : { std::array<int, 2>{ 480, 270 }, { 270, 480 } })
    {
      vtkNew<vtkRARealisticScene> scene;
      scene->AddOrgan(ball->GetOutput(), "liver");
      scene->SetTexturing(mode.Texture);
      scene->SetShading(mode.Shading);
      scene->ResetView();
      BlackBackground(scene);
      auto lit = ratest::Capture(scene->GetRenderer(), size[0], size[1]);
      scene->SetShadows(filter);
      auto shadowed = ratest::Capture(scene->GetRenderer(), size[0], size[1]);
      vtkDataArray* a = lit->GetPointData()->GetScalars();
      vtkDataArray* b = shadowed->GetPointData()->GetScalars();
      int surface = 0, darkened = 0;
      for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
      {
        const double without = Luminance(a, i);
        if (without > 30)
        {
          ++surface;
          darkened += Luminance(b, i) < 0.8 * without;
        }
      }
      std::cout << "filter " << filter << ", shading " << mode.Shading << ", texture "
                << mode.Texture << ", " << size[0] << "x" << size[1] << ": " << darkened << " of "
                << surface << " lit pixels darkened\n";
      ASSERT_GT(surface, 5000);
      // Bump normals light a sliver past the sphere's geometric terminator, which the default
      // light (above and beside the viewer) puts in view, and the sphere rightly shadows it.
      const double allowed = mode.Shading == vtkRARealisticScene::Bump ? 0.03 : 0.01;
      EXPECT_LT(darkened, allowed * surface)
        << filter << " " << mode.Shading << " " << mode.Texture << " " << size[0] << "x" << size[1];
    }
  }
}

TEST(RealisticRendering, TranslucentOrganShowsWhatLiesBehind)
{
  // A ball in front of a wall, seen from the front: through a translucent ball (the
  // gallbladder's look) the wall's colour shows, through an opaque one (generic tissue) it does
  // not; in every mode, and with shadows, where the ball is drawn in the shadow pass.
  vtkNew<vtkSphereSource> ball;
  ball->SetRadius(40);
  ball->SetThetaResolution(48);
  ball->SetPhiResolution(32);
  vtkNew<vtkCubeSource> wall;
  wall->SetCenter(0, 120, 0);
  wall->SetXLength(400);
  wall->SetYLength(20);
  wall->SetZLength(400);
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputConnection(wall->GetOutputPort());
  ball->Update();
  triangles->Update();
  auto centre = [&](const char* look, const char* wallLook, int shading, int shadows)
  {
    vtkNew<vtkRARealisticScene> scene;
    scene->AddOrgan(ball->GetOutput(), look);
    scene->AddOrgan(triangles->GetOutput(), wallLook);
    scene->SetShading(shading);
    scene->SetTexturing(false);
    scene->SetShadows(shadows);
    scene->ResetView();
    BlackBackground(scene);
    auto image = ratest::Capture(scene->GetRenderer(), 200, 200);
    vtkDataArray* v = image->GetPointData()->GetScalars();
    const vtkIdType middle = 100 + 200 * 100;
    return std::array<double, 3>{
      v->GetComponent(middle, 0), v->GetComponent(middle, 1), v->GetComponent(middle, 2)
    };
  };
  auto apart = [](const std::array<double, 3>& a, const std::array<double, 3>& b)
  { return std::abs(a[0] - b[0]) + std::abs(a[1] - b[1]) + std::abs(a[2] - b[2]); };
  for (int shading : { vtkRARealisticScene::Gouraud, vtkRARealisticScene::Phong })
  {
    for (int shadows : { vtkRARealisticScene::NoShadows, vtkRARealisticScene::JitteredShadows })
    {
      const double translucent = apart(centre("gallbladder", "liver", shading, shadows),
        centre("gallbladder", "bone", shading, shadows));
      const double opaque = apart(
        centre("generic", "liver", shading, shadows), centre("generic", "bone", shading, shadows));
      std::cout << "shading " << shading << ", shadows " << shadows
                << ": a red wall for a white one changes the ball's centre by " << translucent
                << " (translucent) and " << opaque << " (opaque)\n";
      EXPECT_GT(translucent, 20) << shading << " " << shadows;
      EXPECT_LT(opaque, 3) << shading << " " << shadows;
    }
  }
}

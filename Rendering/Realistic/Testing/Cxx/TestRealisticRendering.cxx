// The shading modes rendered (OpenGL under Xvfb): non-image assertions on what each mode is for.
#include "vtkCamera.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkLight.h"
#include "vtkPointData.h"
#include "vtkRARealisticScene.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkSphereSource.h"
#include "vtkWindowToImageFilter.h"

#include <gtest/gtest.h>

#include <cmath>

namespace
{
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
  scene->GetRenderer()->GradientBackgroundOff();
  scene->GetRenderer()->SetBackground(0, 0, 0);
  vtkNew<vtkRenderWindow> window;
  window->OffScreenRenderingOn();
  window->SetSize(300, 300);
  window->AddRenderer(scene->GetRenderer());
  window->Render();
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->ReadFrontBufferOff();
  grab->Update();
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->DeepCopy(grab->GetOutput());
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

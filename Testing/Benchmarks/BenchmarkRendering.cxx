// ra-benchmark-rendering MESH... : frames per second of every shading and shadow mode (paper §6)
// beside VTK's default rendering of the same meshes, in one run, off screen at 1920 x 1080
// (under xvfb-run here: Mesa llvmpipe on the CPU; on a GPU machine, its driver).
#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkPolyDataNormals.h"
#include "vtkRARealisticScene.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkXMLPolyDataReader.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace
{
double FramesPerSecond(vtkRenderer* renderer, int frames, int width, int height)
{
  vtkNew<vtkRenderWindow> window;
  window->OffScreenRenderingOn();
  window->SetSize(width, height);
  window->AddRenderer(renderer);
  window->Render(); // shaders, textures and shadow maps made once
  const auto t0 = std::chrono::steady_clock::now();
  for (int f = 0; f < frames; ++f)
  {
    renderer->GetActiveCamera()->Azimuth(360.0 / frames);
    window->Render();
  }
  const double seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  window->RemoveRenderer(renderer);
  return frames / seconds;
}

}

int main(int argc, char* argv[])
{
  std::vector<std::string> paths;
  int frames = 30, width = 1920, height = 1080;
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    if (a == "--frames" && i + 1 < argc)
    {
      frames = std::atoi(argv[++i]);
    }
    else if (a == "--size" && i + 2 < argc)
    {
      width = std::atoi(argv[++i]);
      height = std::atoi(argv[++i]);
    }
    else
    {
      paths.push_back(a);
    }
  }
  if (paths.empty())
  {
    std::fprintf(stderr, "usage: ra-benchmark-rendering [--frames N] [--size W H] MESH.vtp...\n");
    return 2;
  }
  std::vector<vtkSmartPointer<vtkPolyData>> meshes;
  long long triangles = 0;
  for (const std::string& path : paths)
  {
    vtkNew<vtkXMLPolyDataReader> reader;
    reader->SetFileName(path.c_str());
    reader->Update();
    if (reader->GetOutput()->GetNumberOfPolys() == 0)
    {
      std::fprintf(stderr, "ra-benchmark-rendering: %s: no triangles\n", path.c_str());
      return 1;
    }
    meshes.push_back(reader->GetOutput());
    triangles += reader->GetOutput()->GetNumberOfPolys();
  }
  std::printf("%zu meshes, %lld triangles, %d x %d, %d frames orbiting\n\n",
    meshes.size(),
    triangles,
    width,
    height,
    frames);

  // The peer: VTK's default (a mapper and an actor per mesh, normals computed, headlight).
  vtkNew<vtkRenderer> plain;
  for (const auto& mesh : meshes)
  {
    vtkNew<vtkPolyDataNormals> normals;
    normals->SetInputData(mesh);
    normals->SplittingOff();
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputConnection(normals->GetOutputPort());
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    plain->AddActor(actor);
  }
  plain->ResetCamera();
  const double reference = FramesPerSecond(plain, frames, width, height);
  std::printf("| mode | fps | cost vs VTK default |\n|---|---|---|\n");
  std::printf("| VTK default | %.1f | 1.00 |\n", reference);

  struct Mode
  {
    const char* Name;
    int Shading;
    bool Texture;
    int Shadows;
  };
  const Mode modes[] = {
    { "Gouraud", vtkRARealisticScene::Gouraud, false, vtkRARealisticScene::NoShadows },
    { "Phong", vtkRARealisticScene::Phong, false, vtkRARealisticScene::NoShadows },
    { "bump", vtkRARealisticScene::Bump, false, vtkRARealisticScene::NoShadows },
    { "Phong + texture", vtkRARealisticScene::Phong, true, vtkRARealisticScene::NoShadows },
    { "Phong + hard shadows", vtkRARealisticScene::Phong, false, vtkRARealisticScene::HardShadows },
    { "Phong + box PCF", vtkRARealisticScene::Phong, false, vtkRARealisticScene::BoxShadows },
    { "Phong + jittered PCF",
      vtkRARealisticScene::Phong,
      false,
      vtkRARealisticScene::JitteredShadows },
    { "maximum detail (bump + texture + jittered)",
      vtkRARealisticScene::Bump,
      true,
      vtkRARealisticScene::JitteredShadows },
  };
  for (const Mode& mode : modes)
  {
    vtkNew<vtkRARealisticScene> scene;
    for (std::size_t i = 0; i < meshes.size(); ++i)
    {
      scene->AddOrgan(meshes[i], paths[i].c_str()); // the look from the file name
    }
    scene->SetShading(mode.Shading);
    scene->SetTexturing(mode.Texture);
    scene->SetShadows(mode.Shadows);
    scene->ResetView();
    const double fps = FramesPerSecond(scene->GetRenderer(), frames, width, height);
    std::printf("| %s | %.1f | %.2f |\n", mode.Name, fps, reference / fps);
  }
  return 0;
}

// rapid-anatomy view: organs in one scene with the paper's shading modes (§6), interactive, or
// one screenshot, or a timed orbit.
#include "RACommand.h"

#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkInteractorStyleTrackballCamera.h"
#include "vtkPNGWriter.h"
#include "vtkPolyData.h"
#include "vtkRAAtomicFile.h"
#include "vtkRARealisticScene.h"
#include "vtkRenderWindow.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkRenderer.h"
#include "vtkTextActor.h"
#include "vtkTextProperty.h"
#include "vtkWindowToImageFilter.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>

namespace ra
{
namespace
{
struct ViewOptions
{
  std::vector<std::string> Meshes;
  std::string Shading = "phong";
  std::string Shadows = "none";
  bool Texture = false;
  int TextureMapping = 0; ///< vtkRASurfaceTexturing::CHARTS or ::ORTHOGRAPHIC
  bool MaximumDetail = false;
  std::vector<int> Size{ 1280, 800 };
  std::string Screenshot;
  int Frames = 0;
};

int ShadingOf(const std::string& name)
{
  return name == "gouraud"
    ? vtkRARealisticScene::Gouraud
    : (name == "bump" ? vtkRARealisticScene::Bump : vtkRARealisticScene::Phong);
}

struct Interactive
{
  vtkRARealisticScene* Scene;
  vtkRenderWindow* Window;
  vtkTextActor* Readout;
};

void OnKey(vtkObject* caller, unsigned long, void* clientData, void*)
{
  auto* self = static_cast<Interactive*>(clientData);
  const std::string key = static_cast<vtkRenderWindowInteractor*>(caller)->GetKeySym();
  if (key == "1" || key == "2" || key == "3")
  {
    self->Scene->SetShading(key[0] - '1');
  }
  else if (key == "s")
  {
    // none -> hard -> box -> jittered -> none
    self->Scene->SetShadows(self->Scene->GetShadows() == 2 ? -1 : self->Scene->GetShadows() + 1);
  }
  else if (key == "t")
  {
    self->Scene->SetTexturing(!self->Scene->GetTexturing());
  }
  else if (key == "Left" || key == "Right")
  {
    self->Scene->MoveLight(key == "Left" ? -10 : 10, 0);
  }
  else if (key == "Up" || key == "Down")
  {
    self->Scene->MoveLight(0, key == "Up" ? 10 : -10);
  }
  else if (key == "plus" || key == "minus" || key == "KP_Add" || key == "KP_Subtract")
  {
    self->Scene->MoveLight(0, 0, key == "plus" || key == "KP_Add" ? 0.9 : 1.1);
  }
  else
  {
    return;
  }
  self->Window->Render();
}

void OnRendered(vtkObject* caller, unsigned long, void* clientData, void*)
{
  auto* self = static_cast<Interactive*>(clientData);
  const double seconds = static_cast<vtkRenderer*>(caller)->GetLastRenderTimeInSeconds();
  static const char* const modes[] = { "Gouraud", "Phong", "bump" };
  static const char* const shadows[] = {
    "", " + hard shadows", " + box PCF shadows", " + jittered PCF shadows"
  };
  std::ostringstream text;
  text << modes[self->Scene->GetShading()] << (self->Scene->GetTexturing() ? " + texture" : "")
       << shadows[self->Scene->GetShadows() + 1] << "   "
       << static_cast<int>(seconds > 0 ? 1.0 / seconds : 0) << " fps"
       << "   [1/2/3 shading, s shadows, t texture, arrows/+/- light]";
  self->Readout->SetInput(text.str().c_str());
}
}

void AddViewCommand(CLI::App& app)
{
  auto* cmd = app.add_subcommand("view",
    "Show organ meshes with realistic shading (paper section 6); --screenshot renders one image "
    "and exits, --frames N times an orbit");
  auto o = std::make_shared<ViewOptions>();
  cmd
    ->add_option("meshes",
      o->Meshes,
      "Meshes (.vtp, .stl, .ply, .obj, .vtk); a name containing "
      "liver or gallbladder picks that organ's look")
    ->required();
  cmd->add_option("--shading", o->Shading, "gouraud, phong or bump (default phong)")
    ->check(CLI::IsMember({ "gouraud", "phong", "bump" }));
  cmd
    ->add_option("--shadows",
      o->Shadows,
      "none, hard, box (uniform PCF) or jittered (rotated Poisson-disk PCF); default none")
    ->check(CLI::IsMember({ "none", "hard", "box", "jittered" }));
  cmd->add_flag("--texture", o->Texture, "Texture mapping");
  AddTextureMappingOption(*cmd, o->TextureMapping);
  cmd->add_flag("--max-detail",
    o->MaximumDetail,
    "Maximum detail: bump shading, jittered soft shadows and texture");
  cmd->add_option("--size", o->Size, "Window size W H")->expected(2);
  cmd->add_option("--screenshot", o->Screenshot, "Render off screen into this PNG and exit");
  cmd
    ->add_option("--frames",
      o->Frames,
      "Render N frames orbiting the camera, print the frame "
      "rate as JSON and exit")
    ->check(CLI::Range(1, 100000));
  cmd->callback(
    [o]()
    {
      if (!o->Screenshot.empty())
      {
        CheckOutputFile(o->Screenshot);
      }
      vtkNew<vtkRARealisticScene> scene;
      scene->SetTextureMapping(o->TextureMapping);
      for (const std::string& path : o->Meshes)
      {
        vtkSmartPointer<vtkPolyData> mesh = ReadMesh(path);
        if (mesh->GetNumberOfPolys() == 0)
        {
          throw CommandError(path + ": the mesh has no triangles to show");
        }
        // The look comes from the file's folder and name ("liver/model.vtp").
        const std::filesystem::path file(path);
        scene->AddOrgan(mesh, (file.parent_path().filename() / file.filename()).string().c_str());
      }
      scene->SetShading(o->MaximumDetail ? vtkRARealisticScene::Bump : ShadingOf(o->Shading));
      scene->SetTexturing(o->Texture || o->MaximumDetail);
      const std::string shadows = o->MaximumDetail ? "jittered" : o->Shadows;
      scene->SetShadows(shadows == "hard"
          ? vtkRARealisticScene::HardShadows
          : (shadows == "box" ? vtkRARealisticScene::BoxShadows
                              : (shadows == "jittered" ? vtkRARealisticScene::JitteredShadows
                                                       : vtkRARealisticScene::NoShadows)));
      scene->ResetView();

      const char* display = std::getenv("DISPLAY");
      if (!display || !*display)
      {
        throw CommandError("no X display: run under xvfb-run (e.g. xvfb-run -a rapid-anatomy view "
                           "... --screenshot out.png), or from a desktop session");
      }
      vtkNew<vtkRenderWindow> window;
      window->SetSize(o->Size[0], o->Size[1]);
      window->SetWindowName("rapid-anatomy view");
      window->AddRenderer(scene->GetRenderer());
      window->SetMultiSamples(4);
      if (!o->Screenshot.empty() || o->Frames > 0)
      {
        window->OffScreenRenderingOn();
      }
      if (o->Frames > 0)
      {
        window->Render(); // first frame: shader compilation, texture upload
        const auto t0 = std::chrono::steady_clock::now();
        for (int f = 0; f < o->Frames; ++f)
        {
          scene->GetRenderer()->GetActiveCamera()->Azimuth(360.0 / o->Frames);
          window->Render();
        }
        const double seconds =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        static const char* const modes[] = { "gouraud", "phong", "bump" };
        nlohmann::json result = { { "frames", o->Frames },
          { "seconds", seconds },
          { "fps", o->Frames / seconds },
          { "size", o->Size },
          { "shading", modes[scene->GetShading()] },
          { "texture", scene->GetTexturing() },
          { "shadows", shadows } };
        std::cout << result.dump(2) << std::endl;
      }
      if (!o->Screenshot.empty())
      {
        window->Render();
        vtkNew<vtkWindowToImageFilter> grab;
        grab->SetInput(window);
        grab->ReadFrontBufferOff();
        grab->Update();
        vtkRAAtomicFile file(o->Screenshot);
        vtkNew<vtkPNGWriter> png;
        png->SetInputConnection(grab->GetOutputPort());
        png->SetFileName(file.GetTemporaryPath().c_str());
        png->Write();
        std::string error;
        if (png->GetErrorCode() != 0 || !file.Commit(error))
        {
          throw CommandError(o->Screenshot + ": cannot write the screenshot " + error);
        }
        return;
      }
      if (o->Frames > 0)
      {
        return;
      }
      vtkNew<vtkRenderWindowInteractor> interactor;
      interactor->SetRenderWindow(window);
      vtkNew<vtkInteractorStyleTrackballCamera> style;
      interactor->SetInteractorStyle(style);
      vtkNew<vtkTextActor> readout;
      readout->GetTextProperty()->SetFontSize(16);
      readout->SetPosition(10, 10);
      scene->GetRenderer()->AddActor2D(readout);
      Interactive state{ scene, window, readout };
      vtkNew<vtkCallbackCommand> keys, rendered;
      keys->SetCallback(&OnKey);
      keys->SetClientData(&state);
      rendered->SetCallback(&OnRendered);
      rendered->SetClientData(&state);
      interactor->AddObserver(vtkCommand::KeyPressEvent, keys);
      scene->GetRenderer()->AddObserver(vtkCommand::EndEvent, rendered);
      interactor->Initialize();
      window->Render();
      interactor->Start();
    });
}
}

// rapid-anatomy surface: planar contours (.vtp) to a watertight surface (paper §4).
#include "RACommand.h"

#include "vtkRAPlanarContoursToSurface.h"

#include "vtkNew.h"
#include "vtkPolyData.h"

#include <CLI/CLI.hpp>

#include <chrono>
#include <iostream>
#include <memory>

namespace ra
{
vtkSmartPointer<vtkPolyData> ReconstructSurface(vtkPolyData* contours,
  double pointSpacing,
  const std::string& source)
{
  vtkNew<vtkRAPlanarContoursToSurface> surface;
  surface->SetInputData(contours);
  surface->SetPointSpacing(pointSpacing);
  try
  {
    Execute(surface, "reconstructing surface");
  }
  catch (const CommandError& e)
  {
    throw CommandError(source + ": " + e.what());
  }
  return surface->GetOutput();
}

void AddSurfaceCommand(CLI::App& app)
{
  auto* cmd = app.add_subcommand(
    "surface", "Reconstruct a watertight surface from planar contours (paper section 4)");
  auto input = std::make_shared<std::string>();
  auto output = std::make_shared<std::string>();
  auto spacing = std::make_shared<double>(0.0);
  cmd->add_option("--contours,-i", *input, "Planar contours (.vtp), e.g. from 'contours'")
    ->required();
  cmd->add_option("--output,-o", *output, "Surface (.vtp, .stl, .ply, .obj)")->required();
  cmd->add_option(
    "--point-spacing", *spacing, "P_spacing in mm (default: the contours' median edge)");
  cmd->callback(
    [input, output, spacing]()
    {
      CheckOutputFile(*output);
      vtkSmartPointer<vtkPolyData> contours = ReadMesh(*input);
      const auto t0 = std::chrono::steady_clock::now();
      vtkSmartPointer<vtkPolyData> surface = ReconstructSurface(contours, *spacing, *input);
      const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      nlohmann::json stage = DescribeMesh(surface);
      stage["name"] = "reconstruction";
      stage["seconds"] = seconds;
      WriteMesh(surface, *output);
      std::cout << stage.dump(2) << std::endl;
    });
}
}

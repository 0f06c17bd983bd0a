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
  const ReconstructionOptions& options,
  const std::string& source)
{
  vtkNew<vtkRAPlanarContoursToSurface> surface;
  surface->SetInputData(contours);
  surface->SetPointSpacing(options.PointSpacing);
  surface->SetAdvancingRule(options.AdvancingRule);
  if (options.MinimumVotes > 0)
  {
    surface->SetMinimumVotes(options.MinimumVotes);
  }
  if (options.MinimumScore >= 0)
  {
    surface->SetMinimumScore(options.MinimumScore);
  }
  Execute(surface, "reconstructing surface", source);
  return surface->GetOutput();
}

void AddReconstructionOptions(CLI::App& cmd, ReconstructionOptions& o)
{
  cmd.add_option("--point-spacing",
    o.PointSpacing,
    "P_spacing in mm (default: in-plane pixel size; contours: their median edge)");
  cmd.add_flag("!--no-advancing-rule",
    o.AdvancingRule,
    "Leave matched regions to the constrained Delaunay triangulation too");
  cmd.add_option("--min-votes", o.MinimumVotes, "V_min of the proximity matching (default 4)");
  cmd.add_option("--min-score", o.MinimumScore, "S_min of the proximity matching (default 20)");
}

void AddSurfaceCommand(CLI::App& app)
{
  auto* cmd = app.add_subcommand(
    "surface", "Reconstruct a watertight surface from planar contours (paper section 4)");
  auto input = std::make_shared<std::string>();
  auto output = std::make_shared<std::string>();
  auto o = std::make_shared<ReconstructionOptions>();
  cmd->add_option("--contours,-i", *input, "Planar contours (.vtp), e.g. from 'contours'")
    ->required();
  cmd->add_option("--output,-o", *output, "Surface (.vtp, .stl, .ply, .obj)")->required();
  AddReconstructionOptions(*cmd, *o);
  cmd->callback(
    [input, output, o]()
    {
      CheckOutputFile(*output);
      vtkSmartPointer<vtkPolyData> contours = ReadMesh(*input);
      const auto t0 = std::chrono::steady_clock::now();
      vtkSmartPointer<vtkPolyData> surface = ReconstructSurface(contours, *o, *input);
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

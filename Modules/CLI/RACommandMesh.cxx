// rapid-anatomy simplify / remesh: the mesh processing of paper §5 on any closed mesh file.
#include "RACommand.h"

#include "vtkRAAdvancingFrontRemeshing.h"
#include "vtkRAQuadricSimplification.h"

#include "vtkNew.h"
#include "vtkPolyData.h"

#include <CLI/CLI.hpp>

#include <chrono>
#include <iostream>
#include <memory>

namespace ra
{
vtkSmartPointer<vtkPolyData> SimplifyMesh(vtkPolyData* mesh,
  const SimplificationOptions& options,
  const std::string& source)
{
  vtkNew<vtkRAQuadricSimplification> simplify;
  simplify->SetInputData(mesh);
  simplify->SetTargetNumberOfFaces(options.TargetFaces);
  simplify->SetTargetReduction(options.Ratio > 0 ? 1.0 - options.Ratio : 0.0);
  simplify->SetMaximumError(options.MaximumError);
  Execute(simplify, "simplifying", source);
  return simplify->GetOutput();
}

vtkSmartPointer<vtkPolyData> RemeshSurface(vtkPolyData* mesh,
  const RemeshingOptions& options,
  const std::string& source)
{
  vtkNew<vtkRAAdvancingFrontRemeshing> remesh;
  remesh->SetInputData(mesh);
  remesh->SetTargetEdgeLength(options.EdgeLength);
  remesh->SetTargetNumberOfFaces(options.TargetFaces);
  remesh->SetGradeByCurvature(options.GradeByCurvature);
  Execute(remesh, "remeshing", source);
  return remesh->GetOutput();
}

namespace
{
double Since(std::chrono::steady_clock::time_point t0)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}
}

void AddSimplifyCommand(CLI::App& app)
{
  auto* cmd = app.add_subcommand(
    "simplify", "Quadric-error simplification that keeps the mesh closed and manifold (paper 5.1)");
  struct Options
  {
    std::string Input, Output;
    SimplificationOptions Simplification;
  };
  auto o = std::make_shared<Options>();
  cmd->add_option("--input,-i", o->Input, "Closed mesh (.vtp, .vtk, .stl, .ply, .obj)")->required();
  cmd->add_option("--output,-o", o->Output, "Simplified mesh (.vtp, .stl, .ply, .obj)")->required();
  auto* faces = cmd->add_option(
    "--target-faces", o->Simplification.TargetFaces, "Stop at this many triangles (at least 4)");
  auto* ratio = cmd->add_option(
    "--ratio", o->Simplification.Ratio, "Keep this fraction of the triangles (0 to 1)");
  auto* error = cmd->add_option("--max-error",
    o->Simplification.MaximumError,
    "Collapse while the new vertex stays within this RMS distance (mm) of the planes it replaces");
  ratio->check(CLI::Range(0.0, 1.0));
  error->check(CLI::PositiveNumber);
  cmd->callback(
    [o, faces, ratio, error]()
    {
      const int given = (*faces ? 1 : 0) + (*ratio ? 1 : 0) + (*error ? 1 : 0);
      if (given != 1)
      {
        throw CommandError("give exactly one of --target-faces, --ratio, --max-error");
      }
      if (*faces && o->Simplification.TargetFaces < 4)
      {
        throw CommandError("--target-faces must be at least 4 (a closed mesh has no fewer)");
      }
      CheckOutputFile(o->Output);
      vtkSmartPointer<vtkPolyData> mesh = ReadMesh(o->Input);
      const auto t0 = std::chrono::steady_clock::now();
      vtkSmartPointer<vtkPolyData> simplified = SimplifyMesh(mesh, o->Simplification, o->Input);
      nlohmann::json stage = { { "name", "simplification" }, { "seconds", Since(t0) } };
      stage.update(DescribeMesh(simplified, mesh));
      WriteMesh(simplified, o->Output);
      std::cout << stage.dump(2) << std::endl;
    });
}

void AddRemeshCommand(CLI::App& app)
{
  auto* cmd = app.add_subcommand("remesh",
    "Advancing-front remeshing over a smooth virtual geometry, toward angles in [30, 120] degrees "
    "(paper 5.2)");
  struct Options
  {
    std::string Input, Output;
    RemeshingOptions Remeshing;
  };
  auto o = std::make_shared<Options>();
  cmd->add_option("--input,-i", o->Input, "Closed mesh (.vtp, .vtk, .stl, .ply, .obj)")->required();
  cmd->add_option("--output,-o", o->Output, "Remeshed surface (.vtp, .stl, .ply, .obj)")
    ->required();
  cmd
    ->add_option("--edge-length",
      o->Remeshing.EdgeLength,
      "Target edge length in mm (default: from --target-faces, else the input's mean edge)")
    ->check(CLI::PositiveNumber);
  cmd->add_option("--target-faces", o->Remeshing.TargetFaces, "Face count to aim at")
    ->check(CLI::PositiveNumber);
  cmd->add_flag("--grade-by-curvature",
    o->Remeshing.GradeByCurvature,
    "Shorter edges where the surface curves (down to a quarter of the target length), so thin "
    "tubes, fins and rims are gone round, not cut across");
  cmd->callback(
    [o]()
    {
      CheckOutputFile(o->Output);
      vtkSmartPointer<vtkPolyData> mesh = ReadMesh(o->Input);
      const auto t0 = std::chrono::steady_clock::now();
      vtkSmartPointer<vtkPolyData> remeshed = RemeshSurface(mesh, o->Remeshing, o->Input);
      nlohmann::json stage = { { "name", "remeshing" }, { "seconds", Since(t0) } };
      stage.update(DescribeMesh(remeshed, mesh));
      WriteMesh(remeshed, o->Output);
      std::cout << stage.dump(2) << std::endl;
    });
}
}

// rapid-anatomy build: the pipeline so far, from a label map or an RTSTRUCT ROI to a model folder
// with every stage's output and report.json.
#include "RACommand.h"

#include "vtkImageData.h"
#include "vtkPolyData.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <iostream>
#include <memory>

namespace ra
{
namespace
{
using Clock = std::chrono::steady_clock;

double Since(Clock::time_point t0)
{
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

nlohmann::json ContourStage(vtkPolyData* contours, double seconds)
{
  return { { "name", "contours" },
    { "seconds", seconds },
    { "vertices", contours->GetNumberOfPoints() },
    { "faces", 0 },
    { "contours", contours->GetNumberOfLines() },
    { "min_angle", nullptr },
    { "max_angle", nullptr } };
}
} // namespace

nlohmann::json BuildModel(const BuildInput& in, const std::string& dir)
{
  MakeDirectory(dir);
  CheckOutputFile(dir + "/report.json");
  nlohmann::json stages = nlohmann::json::array();
  vtkSmartPointer<vtkPolyData> contours;
  ReconstructionOptions reconstruction = in.Reconstruction;
  double& spacing = reconstruction.PointSpacing;
  auto t0 = Clock::now();
  std::string source;
  if (in.LabelMap)
  {
    source = in.LabelSource;
    contours = ContoursFromLabelMap(in.LabelMap, in.Label, DefaultContourSmoothing(), source);
    if (spacing <= 0)
    {
      // P_spacing defaults to the in-plane pixel size.
      spacing = std::min(in.LabelMap->GetSpacing()[0], in.LabelMap->GetSpacing()[1]);
    }
  }
  else
  {
    source = in.RTStruct;
    contours = ContoursFromRTStruct(in.RTStruct, in.ROI);
  }
  stages.push_back(ContourStage(contours, Since(t0)));
  WriteMesh(contours, dir + "/contours.vtp");

  t0 = Clock::now();
  vtkSmartPointer<vtkPolyData> surface = ReconstructSurface(contours, reconstruction, source);
  const double seconds = Since(t0);
  nlohmann::json stage = { { "name", "reconstruction" }, { "seconds", seconds } };
  stage.update(DescribeMesh(surface));
  stages.push_back(stage);
  WriteMesh(surface, dir + "/surface_initial.vtp");
  for (const char* ext : { ".vtp", ".stl", ".obj", ".ply" })
  {
    WriteMesh(surface, dir + "/model" + ext);
  }
  const nlohmann::json report = {
    { "coordinate_system", "LPS" }, { "input", source }, { "organ", in.Name }, { "stages", stages }
  };
  WriteJSON(report, dir + "/report.json");
  return report;
}

void AddBuildCommand(CLI::App& app)
{
  auto* cmd = app.add_subcommand("build",
    "Build an organ model: contours, surface reconstruction; writes every stage and report.json");
  struct Options
  {
    ContourSource Source;
    ReconstructionOptions Reconstruction;
    std::string Output;
  };
  auto o = std::make_shared<Options>();
  AddContourSourceOptions(*cmd, o->Source);
  AddReconstructionOptions(*cmd, o->Reconstruction);
  cmd->add_option("--output,-o", o->Output, "Output folder (created if missing)")->required();
  cmd->callback(
    [o]()
    {
      const ContourSource& source = o->Source;
      CheckContourSource(source);
      BuildInput in;
      in.Reconstruction = o->Reconstruction;
      if (!source.Labels.empty())
      {
        in.LabelMap = ReadImage(source.Labels);
        in.Label = source.Label;
        in.LabelSource = source.Labels;
        in.Name = "label " + std::to_string(source.Label);
      }
      else
      {
        in.RTStruct = source.RTStruct;
        in.ROI = source.ROI;
        in.Name = source.ROI;
      }
      const nlohmann::json report = BuildModel(in, o->Output);
      std::cout << report.dump(2) << std::endl;
    });
}
}

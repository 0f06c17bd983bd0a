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
    std::string Labels, RTStruct, ROI, Output;
    int Label = 1;
    ReconstructionOptions Reconstruction;
  };
  auto o = std::make_shared<Options>();
  auto* labels =
    cmd->add_option("--labels", o->Labels, "Label map (NIfTI, NRRD, MetaImage, DICOM)");
  cmd->add_option("--label", o->Label, "Label value of the organ")->capture_default_str();
  auto* rt = cmd->add_option("--rtstruct", o->RTStruct, "DICOM RT Structure Set file");
  cmd->add_option("--roi", o->ROI, "ROI name in the RT Structure Set");
  AddReconstructionOptions(*cmd, o->Reconstruction);
  cmd->add_option("--output,-o", o->Output, "Output folder (created if missing)")->required();
  labels->excludes(rt);
  cmd->callback(
    [o]()
    {
      if (o->Labels.empty() == o->RTStruct.empty())
      {
        throw CommandError("give either --labels FILE --label N or --rtstruct FILE --roi NAME");
      }
      if (!o->RTStruct.empty() && o->ROI.empty())
      {
        throw CommandError(o->RTStruct + ": give the ROI with --roi NAME (see 'info')");
      }
      BuildInput in;
      in.Reconstruction = o->Reconstruction;
      if (!o->Labels.empty())
      {
        in.LabelMap = ReadImage(o->Labels);
        in.Label = o->Label;
        in.LabelSource = o->Labels;
        in.Name = "label " + std::to_string(o->Label);
      }
      else
      {
        in.RTStruct = o->RTStruct;
        in.ROI = o->ROI;
        in.Name = o->ROI;
      }
      const nlohmann::json report = BuildModel(in, o->Output);
      std::cout << report.dump(2) << std::endl;
    });
}
}

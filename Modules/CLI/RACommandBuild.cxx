// rapid-anatomy build: the pipeline from a label map or an RTSTRUCT ROI to a model folder with
// every stage's output and report.json: contours, reconstruction (§4), simplification and
// remeshing (§5).
#include "RACommand.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkRAContourSchema.h"
#include "vtkRAOrganTextureSource.h"
#include "vtkRASurfaceFairing.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>

namespace ra
{
namespace
{
using Clock = std::chrono::steady_clock;

/// The model may move off the reconstruction by half the slice gap: where the contours do not
/// say where the surface lies, between two slices, the nearer slice's contour is as good a guess.
constexpr double FairingShareOfSliceGap = 0.5;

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

/// The organ's name (its look, its files' names) when built from a label map: --organ if given,
/// else the file's name where it names a tissue (TotalSegmentator writes one mask per organ:
/// liver.nii.gz, kidney_left.nii.gz), else "label N".
std::string LabelOrganName(const std::string& labelMap, int label, const std::string& organ)
{
  if (!organ.empty())
  {
    return organ;
  }
  std::string stem = std::filesystem::path(labelMap).filename().string();
  stem = stem.substr(0, stem.find('.'));
  if (!stem.empty() && std::string(vtkRAOrganTextureSource::GetLookName(stem.c_str())) != "generic")
  {
    return stem;
  }
  return "label " + std::to_string(label);
}
} // namespace

BuiltModel BuildSurfaces(const BuildInput& in, const std::string& dir)
{
  MakeDirectory(dir);
  CheckOutputFile(dir + "/report.json");
  nlohmann::json stages = nlohmann::json::array();
  if (!in.Segmentation.is_null())
  {
    stages.push_back(in.Segmentation);
  }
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
  nlohmann::json stage = { { "name", "reconstruction" }, { "seconds", Since(t0) } };
  stage.update(DescribeMesh(surface));
  stages.push_back(stage);
  WriteMesh(surface, dir + "/surface_initial.vtp");

  // Simplification to twice the final budget keeps the detail the virtual geometry needs while
  // dropping the reconstruction's excess; a reconstruction already below that is kept.
  const vtkIdType budget = std::min<vtkIdType>(in.TargetFaces, surface->GetNumberOfPolys());
  t0 = Clock::now();
  vtkSmartPointer<vtkPolyData> simplified = surface;
  if (surface->GetNumberOfPolys() > 2 * budget)
  {
    SimplificationOptions simplification;
    simplification.TargetFaces = 2 * budget;
    simplified = SimplifyMesh(surface, simplification, source);
  }
  stage = { { "name", "simplification" },
    { "seconds", Since(t0) },
    { "target_faces", surface->GetNumberOfPolys() > 2 * budget ? 2 * budget : 0 } };
  stage.update(DescribeMesh(simplified, surface));
  stages.push_back(stage);
  WriteMesh(simplified, dir + "/surface_simplified.vtp");

  t0 = Clock::now();
  RemeshingOptions remeshing;
  remeshing.EdgeLength = in.EdgeLength;
  remeshing.TargetFaces = budget;
  remeshing.GradeByCurvature = in.GradeByCurvature;
  vtkSmartPointer<vtkPolyData> model = RemeshSurface(simplified, remeshing, source);
  nlohmann::json fairing = nullptr;
  const double gap = vtkRAContourSchema::MedianSliceGap(contours);
  if (in.Fairing && gap > 0)
  {
    vtkNew<vtkRASurfaceFairing> fair;
    fair->SetInputData(model);
    fair->SetMaximumDisplacement(FairingShareOfSliceGap * gap);
    if (in.LabelMap)
    {
      fair->SetLabelMapData(in.LabelMap);
      fair->SetLabel(in.Label);
      fair->SetHoldContacts(in.HoldContacts);
    }
    Execute(fair, "fairing", source);
    model = fair->GetOutput();
    fairing = { { "slice_gap_mm", gap },
      { "bound_mm", fair->GetMaximumDisplacement() },
      { "largest_displacement_mm", fair->GetLargestDisplacement() },
      { "roughness_before_deg", fair->GetRoughnessBefore() },
      { "vertices_put_back", fair->GetVerticesPutBack() } };
  }
  stage = { { "name", "remeshing" }, { "seconds", Since(t0) }, { "fairing", fairing } };
  if (vtkDataArray* h = model->GetFieldData()->GetArray("TargetEdgeLength"))
  {
    stage["edge_length_mm"] = h->GetComponent(0, 0);
  }
  // Distances are to the reconstructed surface, which the model must stay faithful to.
  stage.update(DescribeMesh(model, surface));
  stages.push_back(stage);
  BuiltModel built;
  built.Report = {
    { "coordinate_system", "LPS" }, { "input", source }, { "organ", in.Name }, { "stages", stages }
  };
  built.Model = model;
  built.Reconstruction = surface;
  return built;
}

void WriteModel(BuiltModel& built, const std::string& dir, int mapping, bool page)
{
  for (const char* ext : { ".vtp", ".stl", ".ply" })
  {
    WriteMesh(built.Model, dir + "/model" + ext);
  }
  const std::string organ = built.Report["organ"].get<std::string>();
  built.Textured = TextureModel(built.Model, organ, mapping);
  built.Report["stages"].push_back(ExportModel(built.Textured, organ, dir, page));
  WriteJSON(built.Report, dir + "/report.json");
}

nlohmann::json BuildModel(const BuildInput& in, const std::string& dir)
{
  BuiltModel built = BuildSurfaces(in, dir);
  WriteModel(built, dir, in.TextureMapping);
  return built.Report;
}

void AddBuildCommand(CLI::App& app)
{
  auto* cmd = app.add_subcommand("build",
    "Build an organ model: [segmentation,] contours, surface reconstruction, simplification, "
    "remeshing; writes every stage and report.json");
  struct Options
  {
    ContourSource Source;
    ReconstructionOptions Reconstruction;
    std::string Output;
    vtkIdType TargetFaces = 30000;
    double EdgeLength = 0;
    bool GradeByCurvature = false;
    bool NoFairing = false;
    int TextureMapping = 0;
    SegmentationOptions Segmentation;
  };
  auto o = std::make_shared<Options>();
  AddContourSourceOptions(*cmd, o->Source);
  AddSegmentationOptions(*cmd, o->Segmentation, false);
  AddReconstructionOptions(*cmd, o->Reconstruction);
  AddTextureMappingOption(*cmd, o->TextureMapping);
  cmd->add_option("--output,-o", o->Output, "Output folder (created if missing)")->required();
  cmd
    ->add_option("--target-faces",
      o->TargetFaces,
      "Faces of the final model (default 30000, a real-time budget; never more than the "
      "reconstruction has)")
    ->check(CLI::Range(20, 100000000));
  cmd
    ->add_option("--edge-length",
      o->EdgeLength,
      "Edge length of the final model in mm (overrides --target-faces)")
    ->check(CLI::PositiveNumber);
  cmd->add_flag("--grade-by-curvature",
    o->GradeByCurvature,
    "Remesh with shorter edges where the surface curves (see remesh --help)");
  cmd->add_flag("--no-fairing",
    o->NoFairing,
    "Keep the slice terraces: no fairing of the model within half the slice gap");
  cmd->callback(
    [o]()
    {
      const ContourSource& source = o->Source;
      const SegmentationOptions& segmentation = o->Segmentation;
      BuildInput in;
      in.Reconstruction = o->Reconstruction;
      in.TargetFaces = o->TargetFaces;
      in.EdgeLength = o->EdgeLength;
      in.GradeByCurvature = o->GradeByCurvature;
      in.Fairing = !o->NoFairing;
      in.TextureMapping = o->TextureMapping;
      if (!segmentation.CT.empty())
      {
        if (!source.Labels.empty() || !source.RTStruct.empty())
        {
          throw CommandError("give either --ct (segment first) or --labels/--rtstruct, not both");
        }
        if (segmentation.Organ.empty() || segmentation.Seed.empty())
        {
          throw CommandError("--ct needs --organ and --seed");
        }
        MakeDirectory(o->Output);
        CheckOutputFile(o->Output + "/labels.nii.gz");
        vtkSmartPointer<vtkImageData> ct = ReadImage(segmentation.CT);
        SegmentationResult result = SegmentOrgan(ct, segmentation);
        WriteImage(result.Labels, o->Output + "/labels.nii.gz");
        in.LabelMap = result.Labels;
        in.Label = 1;
        in.LabelSource = segmentation.CT;
        in.Name = segmentation.Organ;
        in.Segmentation = result.Stage;
      }
      else
      {
        CheckContourSource(source);
        if (!source.Labels.empty())
        {
          in.LabelMap = ReadImage(source.Labels);
          in.Label = source.Label;
          in.LabelSource = source.Labels;
          in.Name = LabelOrganName(source.Labels, source.Label, segmentation.Organ);
        }
        else
        {
          in.RTStruct = source.RTStruct;
          in.ROI = source.ROI;
          in.Name = source.ROI;
        }
      }
      const nlohmann::json report = BuildModel(in, o->Output);
      std::cout << report.dump(2) << std::endl;
    });
}
}

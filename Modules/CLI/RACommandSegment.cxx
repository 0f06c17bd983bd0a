// rapid-anatomy segment: an organ from a CT and one seed point (paper §3), and the segmentation
// stage that `build --ct` runs first.
#include "RACommand.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkRAFlippingFreeDeformationSegmentation.h"
#include "vtkRAMixtureOfGaussiansSegmentation.h"
#include "vtkRAOrganPreset.h"
#include "vtkRAPropagationLearningSegmentation.h"

#include <CLI/CLI.hpp>

#include <chrono>
#include <iostream>
#include <memory>
#include <sstream>

namespace ra
{
void AddSegmentationOptions(CLI::App& cmd, SegmentationOptions& options, bool required)
{
  auto* ct =
    cmd.add_option("--ct", options.CT, "CT image: DICOM folder, .nii/.nii.gz, .nrrd, .mha");
  const std::string preset =
    "Organ preset: liver, gallbladder, or any name (generic soft-tissue preset)";
  auto* organ = cmd.add_option("--organ",
    options.Organ,
    required ? preset
             : preset +
        "; with --labels, the organ's name (default: the file's name where it "
        "names a tissue, else label N)");
  auto* seed =
    cmd.add_option("--seed", options.Seed, "A point inside the organ, patient LPS mm, as X,Y,Z");
  if (required)
  {
    ct->required();
    organ->required();
    seed->required();
  }
  cmd
    .add_option("--method",
      options.Method,
      "propagation (SVM propagation learning) or deformation (flipping-free mesh deformation); "
      "default: the preset's (liver: deformation, gallbladder: propagation)")
    ->check(CLI::IsMember({ "propagation", "deformation" }));
  cmd.add_option("--edits",
    options.Edits,
    "Edited contours (.vtp, from `rapid-anatomy edit`): their slices are kept and propagation "
    "restarts from them (propagation only)");
}

std::array<double, 3> ParseSeed(const std::string& text)
{
  std::array<double, 3> seed{};
  std::istringstream in(text);
  char comma1 = 0, comma2 = 0;
  if (!(in >> seed[0] >> comma1 >> seed[1] >> comma2 >> seed[2]) || comma1 != ',' ||
    comma2 != ',' || !(in >> std::ws).eof())
  {
    throw CommandError("--seed: \"" + text + "\" is not three numbers X,Y,Z (LPS mm)");
  }
  return seed;
}

SegmentationResult SegmentOrgan(vtkImageData* ct, const SegmentationOptions& options)
{
  const auto t0 = std::chrono::steady_clock::now();
  const std::array<double, 3> seed = ParseSeed(options.Seed);
  vtkNew<vtkRAOrganPreset> preset;
  const bool ownPreset = preset->Load(options.Organ.c_str());
  const std::string method = options.Method.empty() ? preset->GetMethod() : options.Method;
  if (!options.Edits.empty() && method != "propagation")
  {
    throw CommandError("--edits: edited contours restart propagation; use --method propagation");
  }

  vtkNew<vtkRAMixtureOfGaussiansSegmentation> start;
  start->SetInputData(ct);
  start->SetPreset(preset);
  start->SetSeedPoint(seed.data());
  Execute(start, "mixture-of-Gaussians start", options.CT);

  SegmentationResult result;
  nlohmann::json stage = { { "name", "segmentation" },
    { "organ", options.Organ },
    { "preset", ownPreset ? options.Organ : std::string("generic") },
    { "method", method },
    { "seed_lps_mm", seed },
    { "organ_intensity_hu", { start->GetOrganMean(), start->GetOrganStandardDeviation() } } };
  if (method == "propagation")
  {
    vtkNew<vtkRAPropagationLearningSegmentation> propagation;
    propagation->SetInputData(ct);
    propagation->SetInitialSegmentationConnection(start->GetOutputPort());
    propagation->SetPreset(preset);
    propagation->SetSeedPoint(seed.data());
    if (!options.Edits.empty())
    {
      propagation->SetEditedContoursData(ReadMesh(options.Edits));
    }
    Execute(
      propagation, "propagation learning", options.Edits.empty() ? options.CT : options.Edits);
    result.Labels = propagation->GetOutput();
    stage["slices"] = { propagation->GetFirstSlice(), propagation->GetLastSlice() };
    stage["classified_slices"] = propagation->GetClassifiedSlices();
    stage["edited_slices"] = propagation->GetEditedSlices();
    stage["volume_ml"] = propagation->GetSegmentedVolume();
  }
  else
  {
    vtkNew<vtkRAFlippingFreeDeformationSegmentation> deformation;
    deformation->SetInputData(ct);
    deformation->SetInitialSegmentationConnection(start->GetOutputPort());
    deformation->SetPreset(preset);
    Execute(deformation, "mesh deformation", options.CT);
    result.Labels = deformation->GetOutput();
    result.Surface = deformation->GetSurfaceOutput();
    stage["iterations"] = deformation->GetIterations();
    stage["avoided_flips"] = deformation->GetAvoidedFlips();
    stage["avoided_intersections"] = deformation->GetAvoidedIntersections();
    stage["volume_ml"] = deformation->GetSegmentedVolume();
  }
  stage["mixture_start_volume_ml"] = start->GetSegmentedVolume();
  const double volume = stage["volume_ml"].get<double>();
  stage["expected_volume_ml"] = { preset->GetMinimumVolume(), preset->GetMaximumVolume() };
  if (volume < preset->GetMinimumVolume() || volume > preset->GetMaximumVolume())
  {
    std::ostringstream warning;
    warning << "the segmented " << options.Organ << " has " << volume << " ml, outside the "
            << preset->GetMinimumVolume() << "-" << preset->GetMaximumVolume()
            << " ml expected: is the seed inside the organ?";
    stage["warning"] = warning.str();
    std::cerr << "rapid-anatomy: warning: " << options.CT << ": " << warning.str() << std::endl;
  }
  stage["seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  result.Stage = stage;
  return result;
}

double LabelDice(vtkImageData* first, int a, vtkImageData* second, int b)
{
  vtkDataArray* x = first->GetPointData()->GetScalars();
  vtkDataArray* y = second->GetPointData()->GetScalars();
  if (!x || !y || x->GetNumberOfTuples() != y->GetNumberOfTuples())
  {
    return -1;
  }
  double both = 0, inX = 0, inY = 0;
  for (vtkIdType i = 0; i < x->GetNumberOfTuples(); ++i)
  {
    const bool p = x->GetTuple1(i) == a, q = y->GetTuple1(i) == b;
    both += p && q;
    inX += p;
    inY += q;
  }
  return inX + inY > 0 ? 2 * both / (inX + inY) : 1.0;
}

void AddSegmentCommand(CLI::App& app)
{
  auto* cmd = app.add_subcommand("segment",
    "Segment an organ from a CT and one seed point (mixture-of-Gaussians start, then SVM "
    "propagation learning or flipping-free mesh deformation); writes a label map");
  auto o = std::make_shared<SegmentationOptions>();
  auto output = std::make_shared<std::string>();
  auto surface = std::make_shared<std::string>();
  AddSegmentationOptions(*cmd, *o, true);
  cmd->add_option("--output,-o", *output, "Label map to write (.nii.gz, .nrrd, .mha)")->required();
  cmd->add_option("--surface", *surface, "Also write the deformed surface (deformation only)");
  cmd->callback(
    [o, output, surface]()
    {
      CheckOutputFile(*output);
      vtkSmartPointer<vtkImageData> ct = ReadImage(o->CT);
      SegmentationResult result = SegmentOrgan(ct, *o);
      WriteImage(result.Labels, *output);
      if (!surface->empty())
      {
        if (!result.Surface)
        {
          throw CommandError("--surface: only the deformation method makes a surface");
        }
        WriteMesh(result.Surface, *surface);
      }
      std::cout << result.Stage.dump(2) << std::endl;
    });
}
}

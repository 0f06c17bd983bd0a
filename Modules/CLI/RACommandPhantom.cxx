// rapid-anatomy phantom: the synthetic abdominal CT and its label map, written as NIfTI.
#include "RACommand.h"

#include "vtkRAAbdominalPhantomSource.h"

#include "vtkImageData.h"
#include "vtkNew.h"

#include <CLI/CLI.hpp>

#include <iostream>
#include <memory>

namespace ra
{
std::pair<vtkSmartPointer<vtkImageData>, vtkSmartPointer<vtkImageData>> WritePhantom(
  const PhantomOptions& o,
  const std::string& dir)
{
  MakeDirectory(dir);
  vtkNew<vtkRAAbdominalPhantomSource> phantom;
  phantom->SetDimensions(o.Size, o.Size);
  phantom->SetNumberOfSlices(o.Slices);
  phantom->SetSliceSpacing(o.SliceSpacing);
  phantom->SetPixelSpacing(o.PixelSpacing);
  phantom->SetSeed(o.Seed);
  phantom->SetNoiseStandardDeviation(o.Noise);
  Execute(phantom, "generating phantom");
  vtkSmartPointer<vtkImageData> ct = vtkImageData::SafeDownCast(phantom->GetOutputDataObject(0));
  vtkSmartPointer<vtkImageData> labels =
    vtkImageData::SafeDownCast(phantom->GetOutputDataObject(1));
  WriteImage(ct, dir + "/ct.nii.gz");
  WriteImage(labels, dir + "/labels.nii.gz");
  nlohmann::json table = nlohmann::json::object();
  for (int l = 1; l < vtkRAAbdominalPhantomSource::NumberOfLabels; ++l)
  {
    table[std::to_string(l)] = vtkRAAbdominalPhantomSource::GetLabelName(l);
  }
  WriteJSON({ { "labels", table }, { "seed", o.Seed }, { "coordinate_system", "LPS" } },
    dir + "/labels.json");
  return { ct, labels };
}

void AddPhantomCommand(CLI::App& app)
{
  auto* cmd = app.add_subcommand(
    "phantom", "Write the synthetic abdominal CT (ct.nii.gz) and its label map (labels.nii.gz)");
  auto o = std::make_shared<PhantomOptions>();
  auto dir = std::make_shared<std::string>();
  cmd->add_option("--output,-o", *dir, "Output folder (created if missing)")->required();
  cmd->add_option("--slices", o->Slices, "Number of axial slices")
    ->check(CLI::Range(2, 4096))
    ->capture_default_str();
  cmd->add_option("--spacing", o->SliceSpacing, "Slice spacing in mm")
    ->check(CLI::Range(0.05, 20.0))
    ->capture_default_str();
  cmd->add_option("--size", o->Size, "In-plane pixels per side")
    ->check(CLI::Range(16, 2048))
    ->capture_default_str();
  cmd->add_option("--pixel-spacing", o->PixelSpacing, "In-plane pixel size in mm")
    ->check(CLI::Range(0.05, 20.0))
    ->capture_default_str();
  cmd->add_option("--seed", o->Seed, "Noise seed (same seed, same volume)")->capture_default_str();
  cmd->add_option("--noise", o->Noise, "Noise standard deviation in HU")
    ->check(CLI::Range(0.0, 500.0))
    ->capture_default_str();
  cmd->callback(
    [o, dir]()
    {
      WritePhantom(*o, *dir);
      std::cerr << "wrote " << *dir << "/ct.nii.gz, " << *dir << "/labels.nii.gz and " << *dir
                << "/labels.json\n";
    });
}
}

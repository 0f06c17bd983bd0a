// rapid-anatomy demo: the whole pipeline, as far as it exists, on the built-in phantom.
#include "RACommand.h"

#include "vtkRAAbdominalPhantomSource.h"

#include "vtkImageData.h"

#include <CLI/CLI.hpp>

#include <chrono>
#include <iostream>
#include <memory>

namespace ra
{
void AddDemoCommand(CLI::App& app)
{
  auto* cmd = app.add_subcommand(
    "demo", "Run the pipeline on the built-in phantom and write every stage's output");
  auto dir = std::make_shared<std::string>("demo-output");
  cmd->add_option("--output,-o", *dir, "Output folder")->capture_default_str();
  cmd->callback(
    [dir]()
    {
      MakeDirectory(*dir);
      const auto start = std::chrono::steady_clock::now();
      auto images = WritePhantom(PhantomOptions(), *dir + "/phantom");
      nlohmann::json organs = nlohmann::json::array();
      for (int label :
        { vtkRAAbdominalPhantomSource::Liver, vtkRAAbdominalPhantomSource::Gallbladder })
      {
        // Segmented from the CT, seeded where a user would click; the phantom's own labels
        // only grade the result.
        BuildInput in;
        in.Name = vtkRAAbdominalPhantomSource::GetLabelName(label);
        double seed[3];
        vtkRAAbdominalPhantomSource::GetOrganSeedPoint(label, seed);
        SegmentationOptions segmentation;
        segmentation.CT = *dir + "/phantom/ct.nii.gz";
        segmentation.Organ = in.Name;
        segmentation.Seed =
          std::to_string(seed[0]) + "," + std::to_string(seed[1]) + "," + std::to_string(seed[2]);
        SegmentationResult result = SegmentOrgan(images.first, segmentation);
        result.Stage["dice_vs_phantom_labels"] = LabelDice(result.Labels, 1, images.second, label);
        MakeDirectory(*dir + "/" + in.Name);
        WriteImage(result.Labels, *dir + "/" + in.Name + "/labels.nii.gz");
        in.LabelMap = result.Labels;
        in.Label = 1;
        in.LabelSource = segmentation.CT;
        in.Segmentation = result.Stage;
        organs.push_back(BuildModel(in, *dir + "/" + in.Name));
      }
      const double total =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      WriteJSON({ { "coordinate_system", "LPS" },
                  { "input", "built-in phantom" },
                  { "seconds", total },
                  { "organs", organs } },
        *dir + "/report.json");
      std::cout << "Demo outputs in " << *dir << "/ (" << total << " s):\n"
                << "  phantom/ct.nii.gz, phantom/labels.nii.gz  synthetic abdominal CT and labels\n"
                << "  liver/, gallbladder/  labels.nii.gz (segmented from the CT), contours.vtp, "
                   "surface_initial.vtp, surface_simplified.vtp, "
                   "model.{vtp,stl,obj,ply},"
                   " report.json\n"
                << "  report.json  all stages of both organs\n";
    });
}
}

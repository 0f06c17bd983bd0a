// rapid-anatomy demo: the whole pipeline, as far as it exists, on the built-in phantom.
#include "RACommand.h"

#include "vtkRAAbdominalPhantomSource.h"

#include "vtkImageData.h"
#include "vtkPolyData.h"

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
      using Clock = std::chrono::steady_clock;
      MakeDirectory(*dir);
      const auto start = Clock::now();
      auto images = WritePhantom(PhantomOptions(), *dir + "/phantom");
      nlohmann::json organs = nlohmann::json::array();
      for (int label :
        { vtkRAAbdominalPhantomSource::Liver, vtkRAAbdominalPhantomSource::Gallbladder })
      {
        const std::string name = vtkRAAbdominalPhantomSource::GetLabelName(label);
        const std::string organDir = *dir + "/" + name;
        MakeDirectory(organDir);
        const auto t0 = Clock::now();
        vtkSmartPointer<vtkPolyData> contours = ContoursFromLabelMap(
          images.second, label, DefaultContourSmoothing(), *dir + "/phantom/labels.nii.gz");
        const double seconds = std::chrono::duration<double>(Clock::now() - t0).count();
        WriteMesh(contours, organDir + "/contours.vtp");
        organs.push_back({ { "organ", name },
          { "label", label },
          { "stages",
            { { { "name", "contours" },
              { "seconds", seconds },
              { "vertices", contours->GetNumberOfPoints() },
              { "contours", contours->GetNumberOfLines() } } } } });
      }
      const double total = std::chrono::duration<double>(Clock::now() - start).count();
      WriteJSON({ { "coordinate_system", "LPS" },
                  { "input", "built-in phantom" },
                  { "seconds", total },
                  { "organs", organs } },
        *dir + "/report.json");
      std::cout
        << "Demo outputs in " << *dir << "/:\n"
        << "  phantom/ct.nii.gz, phantom/labels.nii.gz   synthetic abdominal CT and labels\n"
        << "  liver/contours.vtp, gallbladder/contours.vtp   planar contours per slice\n"
        << "  report.json   stage timings and sizes\n";
    });
}
}

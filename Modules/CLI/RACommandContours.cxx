// rapid-anatomy contours: a label of a label map, or an RTSTRUCT ROI, as planar contours (.vtp).
#include "RACommand.h"

#include "vtkRAAtomicFile.h"

#include "vtkImageData.h"
#include "vtkPolyData.h"

#include <CLI/CLI.hpp>

#include <iostream>
#include <memory>

namespace ra
{
namespace
{
struct ContoursOptions
{
  ContourSource Source;
  std::string Output;
  double Smoothing = DefaultContourSmoothing();
};
} // namespace

void AddContoursCommand(CLI::App& app)
{
  auto* cmd = app.add_subcommand(
    "contours", "Extract the planar contours of a label (label map) or an ROI (RTSTRUCT)");
  auto o = std::make_shared<ContoursOptions>();
  AddContourSourceOptions(*cmd, o->Source);
  cmd->add_option("--smoothing", o->Smoothing, "In-plane Gaussian sigma in pixels (label maps)")
    ->capture_default_str();
  cmd->add_option("--output,-o", o->Output, "Output contours (.vtp)")->required();
  cmd->callback(
    [o]()
    {
      const ContourSource& in = o->Source;
      CheckContourSource(in);
      if (vtkRAAtomicFile::GetExtension(o->Output) != ".vtp")
      {
        throw CommandError(o->Output + ": contours are written as .vtp");
      }
      CheckOutputFile(o->Output);
      vtkSmartPointer<vtkPolyData> contours = !in.Labels.empty()
        ? ContoursFromLabelMap(ReadImage(in.Labels), in.Label, o->Smoothing, in.Labels)
        : ContoursFromRTStruct(in.RTStruct, in.ROI);
      WriteMesh(contours, o->Output);
      std::cerr << "wrote " << contours->GetNumberOfLines() << " contours to " << o->Output << "\n";
    });
}
}

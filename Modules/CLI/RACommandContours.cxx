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
  std::string Labels;
  int Label = 1;
  std::string RTStruct;
  std::string ROI;
  std::string Output;
  double Smoothing = DefaultContourSmoothing();
};
} // namespace

void AddContoursCommand(CLI::App& app)
{
  auto* cmd = app.add_subcommand(
    "contours", "Extract the planar contours of a label (label map) or an ROI (RTSTRUCT)");
  auto o = std::make_shared<ContoursOptions>();
  auto* labels =
    cmd->add_option("--labels", o->Labels, "Label map (NIfTI, NRRD, MetaImage, DICOM)");
  cmd->add_option("--label", o->Label, "Label value of the organ")->capture_default_str();
  auto* rt = cmd->add_option("--rtstruct", o->RTStruct, "DICOM RT Structure Set file");
  cmd->add_option("--roi", o->ROI, "ROI name in the RT Structure Set");
  cmd->add_option("--smoothing", o->Smoothing, "In-plane Gaussian sigma in pixels (label maps)")
    ->capture_default_str();
  cmd->add_option("--output,-o", o->Output, "Output contours (.vtp)")->required();
  labels->excludes(rt);
  cmd->callback(
    [o]()
    {
      if (o->Labels.empty() == o->RTStruct.empty())
      {
        throw CommandError("give either --labels FILE --label N or --rtstruct FILE --roi NAME");
      }
      if (vtkRAAtomicFile::GetExtension(o->Output) != ".vtp")
      {
        throw CommandError(o->Output + ": contours are written as .vtp");
      }
      CheckOutputFile(o->Output);
      vtkSmartPointer<vtkPolyData> contours;
      if (!o->Labels.empty())
      {
        vtkSmartPointer<vtkImageData> image = ReadImage(o->Labels);
        contours = ContoursFromLabelMap(image, o->Label, o->Smoothing, o->Labels);
      }
      else
      {
        if (o->ROI.empty())
        {
          throw CommandError(o->RTStruct + ": give the ROI with --roi NAME (see 'info')");
        }
        contours = ContoursFromRTStruct(o->RTStruct, o->ROI);
      }
      WriteMesh(contours, o->Output);
      std::cerr << "wrote " << contours->GetNumberOfLines() << " contours to " << o->Output << "\n";
    });
}
}

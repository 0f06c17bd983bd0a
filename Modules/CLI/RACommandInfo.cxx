// rapid-anatomy info INPUT: what a file or DICOM folder holds, as JSON on stdout.
#include "RACommand.h"

#include "vtkRAMedicalImageReader.h"
#include "vtkRARTStructReader.h"

#include "vtkImageData.h"
#include "vtkNew.h"

#include <CLI/CLI.hpp>

#include <iostream>
#include <memory>

namespace ra
{
namespace
{
nlohmann::json DescribeRTStruct(const std::string& path)
{
  vtkNew<vtkRARTStructReader> reader;
  reader->SetFileName(path.c_str());
  // Listing needs the header pass only; no ROI is chosen.
  reader->UpdateInformation();
  if (reader->GetNumberOfROIs() == 0)
  {
    throw CommandError(path + ": the RT Structure Set lists no ROIs");
  }
  nlohmann::json rois = nlohmann::json::array();
  for (int i = 0; i < reader->GetNumberOfROIs(); ++i)
  {
    rois.push_back({ { "number", reader->GetROINumberByIndex(i) },
      { "name", reader->GetROINameByIndex(i) },
      { "contours", reader->GetROIContourCount(i) },
      { "slices", reader->GetROISliceCount(i) } });
  }
  return {
    { "path", path }, { "kind", "rtstruct" }, { "coordinate_system", "LPS" }, { "rois", rois }
  };
}

nlohmann::json DescribeImageFile(const std::string& path, const std::string& series)
{
  vtkNew<vtkRAMedicalImageReader> reader;
  reader->SetFileName(path.c_str());
  reader->SetSeriesInstanceUID(series.c_str());
  Execute(reader, "reading image");
  nlohmann::json info = {
    { "path", path }, { "kind", reader->GetInputKind() }, { "format", reader->GetFormatName() }
  };
  info.update(DescribeImage(reader->GetOutput()));
  if (reader->GetNumberOfSeries() > 0)
  {
    nlohmann::json list = nlohmann::json::array();
    for (int i = 0; i < reader->GetNumberOfSeries(); ++i)
    {
      list.push_back(
        { { "uid", reader->GetSeriesUID(i) }, { "slices", reader->GetSeriesSliceCount(i) } });
    }
    info["series"] = list;
    info["selected_series"] = reader->GetSelectedSeriesUID();
  }
  return info;
}
} // namespace

void AddInfoCommand(CLI::App& app)
{
  auto* cmd =
    app.add_subcommand("info", "Describe an image, DICOM folder or RT Structure Set as JSON");
  auto path = std::make_shared<std::string>();
  auto series = std::make_shared<std::string>();
  cmd->add_option("INPUT", *path, "DICOM folder, NIfTI/NRRD/MetaImage file, or RTSTRUCT file")
    ->required();
  cmd->add_option("--series", *series, "DICOM Series Instance UID (default: the largest series)");
  cmd->callback(
    [path, series]()
    {
      const nlohmann::json info = vtkRARTStructReader::IsRTStructFile(path->c_str())
        ? DescribeRTStruct(*path)
        : DescribeImageFile(*path, *series);
      std::cout << info.dump(2) << std::endl;
    });
}
}

#include "RACommand.h"

#include "vtkRAAtomicFile.h"
#include "vtkRALabelMapToContours.h"
#include "vtkRAMedicalImageReader.h"
#include "vtkRAMedicalImageWriter.h"
#include "vtkRAMeshQuality.h"
#include "vtkRAMeshWriter.h"
#include "vtkRARTStructReader.h"

#include "vtkAlgorithm.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkMatrix3x3.h"
#include "vtkNew.h"
#include "vtkOBJReader.h"
#include "vtkPLYReader.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkPolyDataReader.h"
#include "vtkSTLReader.h"
#include "vtkXMLPolyDataReader.h"

#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>

#include <unistd.h>

namespace ra
{
namespace
{
/// The organ this thread works on, when organs are built side by side (ScopedOrganContext).
thread_local std::string OrganContext;

/// vtkErrorMacro text is "ERROR: In file.cxx, line N\nvtkClass (0x...): message\n\n"; users need
/// only the message.
std::string CleanMessage(const char* text)
{
  std::string s = text ? text : "";
  const auto marker = s.find("): ");
  if (marker != std::string::npos)
  {
    s = s.substr(marker + 3);
  }
  while (!s.empty() && (s.back() == '\n' || s.back() == ' '))
  {
    s.pop_back();
  }
  return s;
}

class Monitor : public vtkCommand
{
public:
  static Monitor* New() { return new Monitor; }

  void Execute(vtkObject*, unsigned long event, void* data) override
  {
    if (event == vtkCommand::ErrorEvent)
    {
      if (this->Error.empty())
      {
        this->Error = CleanMessage(static_cast<const char*>(data));
      }
    }
    else if (event == vtkCommand::WarningEvent)
    {
      // One write per line, so that lines of organs built side by side never mix.
      const std::string line =
        "rapid-anatomy: warning: " + (OrganContext.empty() ? "" : OrganContext + ": ") +
        CleanMessage(static_cast<const char*>(data)) + "\n";
      std::cerr << line << std::flush;
    }
    else if (event == vtkCommand::ProgressEvent && this->Terminal && OrganContext.empty())
    {
      const double progress = *static_cast<double*>(data);
      const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - this->Start).count();
      if (elapsed > 1.0)
      {
        const int width = 30, filled = static_cast<int>(progress * width + 0.5);
        std::fprintf(stderr,
          "\r%-24.24s [%s%s] %3d%%",
          this->What.c_str(),
          std::string(filled, '#').c_str(),
          std::string(width - filled, '.').c_str(),
          static_cast<int>(progress * 100 + 0.5));
        this->Drawn = true;
      }
    }
  }

  void Finish()
  {
    if (this->Drawn)
    {
      std::fprintf(stderr, "\r%60s\r", "");
    }
  }

  std::string What;
  std::string Error;
  bool Terminal = ::isatty(STDERR_FILENO) != 0;
  bool Drawn = false;
  std::chrono::steady_clock::time_point Start = std::chrono::steady_clock::now();
};
} // namespace

ScopedOrganContext::ScopedOrganContext(const std::string& organ)
{
  OrganContext = organ;
}

ScopedOrganContext::~ScopedOrganContext()
{
  OrganContext.clear();
}

std::string VtkErrorText(const char* text)
{
  return CleanMessage(text);
}

void Execute(vtkAlgorithm* algorithm, const std::string& what, const std::string& source)
{
  const std::string prefix = source.empty() ? "" : source + ": ";
  vtkNew<Monitor> monitor;
  monitor->What = what;
  const unsigned long events[] = {
    vtkCommand::ErrorEvent, vtkCommand::WarningEvent, vtkCommand::ProgressEvent
  };
  unsigned long tags[3];
  for (int i = 0; i < 3; ++i)
  {
    tags[i] = algorithm->AddObserver(events[i], monitor);
  }
  algorithm->Update();
  monitor->Finish();
  for (unsigned long tag : tags)
  {
    algorithm->RemoveObserver(tag);
  }
  if (!monitor->Error.empty())
  {
    throw CommandError(prefix + monitor->Error);
  }
  if (algorithm->GetNumberOfOutputPorts() > 0 && !algorithm->GetOutputDataObject(0))
  {
    throw CommandError(prefix + what + " produced no output");
  }
}

vtkSmartPointer<vtkImageData> ReadImage(const std::string& path, const std::string& seriesUID)
{
  vtkNew<vtkRAMedicalImageReader> reader;
  reader->SetFileName(path.c_str());
  reader->SetSeriesInstanceUID(seriesUID.c_str());
  Execute(reader, "reading image");
  vtkSmartPointer<vtkImageData> image = reader->GetOutput();
  if (!image->GetPointData()->GetScalars())
  {
    throw CommandError(path + ": no image was read");
  }
  return image;
}

double DefaultContourSmoothing()
{
  return vtkNew<vtkRALabelMapToContours>()->GetSmoothingSigma();
}

vtkSmartPointer<vtkPolyData> ContoursFromLabelMap(vtkImageData* labels,
  int label,
  double smoothingSigma,
  const std::string& source)
{
  vtkNew<vtkRALabelMapToContours> contours;
  contours->SetInputData(labels);
  contours->SetLabel(label);
  contours->SetSmoothingSigma(smoothingSigma);
  Execute(contours, "extracting contours", source);
  return contours->GetOutput();
}

vtkSmartPointer<vtkPolyData> ContoursFromRTStruct(const std::string& path, const std::string& roi)
{
  vtkNew<vtkRARTStructReader> reader;
  reader->SetFileName(path.c_str());
  reader->SetROIName(roi.c_str());
  Execute(reader, "reading RT structures");
  return reader->GetOutput();
}

void CheckOutputFile(const std::string& path)
{
  const std::string problem = vtkRAAtomicFile(path).CheckWritable();
  if (!problem.empty())
  {
    throw CommandError(path + ": " + problem);
  }
}

void MakeDirectory(const std::string& dir)
{
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (!std::filesystem::is_directory(dir, ec))
  {
    throw CommandError(dir + ": cannot create the output folder");
  }
}

namespace
{
template<class Reader>
vtkSmartPointer<vtkAlgorithm> MakeReader(const std::string& path)
{
  auto reader = vtkSmartPointer<Reader>::New();
  reader->SetFileName(path.c_str());
  return reader;
}
} // namespace

void AddContourSourceOptions(CLI::App& cmd, ContourSource& source)
{
  auto* labels =
    cmd.add_option("--labels", source.Labels, "Label map (NIfTI, NRRD, MetaImage, DICOM)");
  cmd.add_option("--label", source.Label, "Label value of the organ")->capture_default_str();
  auto* rt = cmd.add_option("--rtstruct", source.RTStruct, "DICOM RT Structure Set file");
  cmd.add_option("--roi", source.ROI, "ROI name in the RT Structure Set");
  labels->excludes(rt);
}

void CheckContourSource(const ContourSource& source)
{
  if (source.Labels.empty() == source.RTStruct.empty())
  {
    throw CommandError("give either --labels FILE --label N or --rtstruct FILE --roi NAME");
  }
  if (!source.RTStruct.empty() && source.ROI.empty())
  {
    throw CommandError(source.RTStruct + ": give the ROI with --roi NAME (see 'info')");
  }
}

vtkSmartPointer<vtkPolyData> ReadMesh(const std::string& path)
{
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
  {
    throw CommandError(path + ": no such file");
  }
  const std::string ext = vtkRAAtomicFile::GetExtension(path);
  vtkSmartPointer<vtkAlgorithm> reader;
  if (ext == ".vtp")
  {
    reader = MakeReader<vtkXMLPolyDataReader>(path);
  }
  else if (ext == ".vtk")
  {
    reader = MakeReader<vtkPolyDataReader>(path);
  }
  else if (ext == ".stl")
  {
    reader = MakeReader<vtkSTLReader>(path);
  }
  else if (ext == ".ply")
  {
    reader = MakeReader<vtkPLYReader>(path);
  }
  else if (ext == ".obj")
  {
    reader = MakeReader<vtkOBJReader>(path);
  }
  else
  {
    throw CommandError(
      path + ": unsupported mesh extension '" + ext + "' (use .vtp, .vtk, .stl, .ply or .obj)");
  }
  Execute(reader, "reading mesh", path);
  vtkSmartPointer<vtkPolyData> mesh = vtkPolyData::SafeDownCast(reader->GetOutputDataObject(0));
  if (!mesh || mesh->GetNumberOfPoints() == 0)
  {
    throw CommandError(path + ": not a readable mesh (no points)");
  }
  return mesh;
}

nlohmann::json DescribeMesh(vtkPolyData* mesh, vtkPolyData* reference)
{
  vtkNew<vtkRAMeshQuality> quality;
  quality->SetInputData(mesh);
  // The kernel's grid test: CGAL's answers in about half its time on reconstructions (the
  // tests count with CGAL).
  quality->SetSelfIntersectionTestToGrid();
  if (reference)
  {
    quality->SetInputData(1, reference);
  }
  Execute(quality, "measuring mesh");
  nlohmann::json d = { { "vertices", quality->GetNumberOfVertices() },
    { "faces", quality->GetNumberOfTriangles() },
    { "min_angle", quality->GetMinimumAngle() },
    { "max_angle", quality->GetMaximumAngle() },
    { "angle_histogram_10deg", quality->GetAngleHistogram() },
    { "watertight", quality->GetWatertight() },
    { "manifold", quality->GetNonManifoldEdges() == 0 },
    { "consistently_oriented", quality->GetConsistentlyOriented() },
    { "self_intersections", quality->GetSelfIntersections() },
    { "genus", quality->GetGenus() },
    { "components", quality->GetNumberOfComponents() },
    { "volume_ml", quality->GetVolume() / 1000.0 },
    { "area_mm2", quality->GetArea() },
    { "roughness_deg", quality->GetMeanNormalDeviation() } };
  if (reference)
  {
    d["mean_distance_to_previous_mm"] = quality->GetMeanDistance();
    d["hausdorff_to_previous_mm"] = quality->GetHausdorffDistance();
  }
  // Reconstruction bookkeeping, when the mesh carries it.
  const std::pair<const char*, const char*> counts[] = { { "StitchedRegions",
                                                           "regions_advancing_rule" },
    { "OtherRegions", "regions_cdt" },
    { "ContourRepairs", "contour_repairs" } };
  for (const auto& c : counts)
  {
    if (vtkDataArray* a = mesh->GetFieldData()->GetArray(c.first))
    {
      d[c.second] = static_cast<int>(a->GetComponent(0, 0));
    }
  }
  return d;
}

void WriteMesh(vtkPolyData* mesh, const std::string& path)
{
  vtkNew<vtkRAMeshWriter> writer;
  writer->SetFileName(path.c_str());
  writer->SetInputData(mesh);
  Execute(writer, "writing mesh");
}

void WriteImage(vtkImageData* image, const std::string& path)
{
  vtkNew<vtkRAMedicalImageWriter> writer;
  writer->SetFileName(path.c_str());
  writer->SetInputData(image);
  Execute(writer, "writing image");
}

void WriteJSON(const nlohmann::json& value, const std::string& path)
{
  vtkRAAtomicFile file(path);
  const std::string problem = file.CheckWritable();
  if (!problem.empty())
  {
    throw CommandError(path + ": " + problem);
  }
  {
    std::ofstream out(file.GetTemporaryPath());
    out << value.dump(2) << "\n";
    if (!out)
    {
      throw CommandError(path + ": write failed");
    }
  }
  std::string error;
  if (!file.Commit(error))
  {
    throw CommandError(path + ": " + error);
  }
}

nlohmann::json DescribeImage(vtkImageData* image)
{
  int dims[3];
  image->GetDimensions(dims);
  const double* spacing = image->GetSpacing();
  const double* origin = image->GetOrigin();
  const double* d = image->GetDirectionMatrix()->GetData();
  double range[2] = { 0, 0 };
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  if (scalars)
  {
    scalars->GetRange(range);
  }
  return { { "dimensions", { dims[0], dims[1], dims[2] } },
    { "spacing", { spacing[0], spacing[1], spacing[2] } },
    { "origin", { origin[0], origin[1], origin[2] } },
    { "direction", std::vector<double>(d, d + 9) },
    { "coordinate_system", "LPS" },
    { "scalar_type", scalars ? scalars->GetDataTypeAsString() : "none" },
    { "value_range", { range[0], range[1] } } };
}
}

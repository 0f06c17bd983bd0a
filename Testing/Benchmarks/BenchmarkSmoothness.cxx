// Smooth and faithful at once: `rapid-anatomy build` (faired within half the slice gap, and with
// --no-fairing) beside 3D Slicer's label-map recipe (flying edges + windowed sinc), decimated to
// our face count, on the shared TotalSegmentator liver and gallbladder, the phantom's organs and
// two RT Structure Set ROIs (rasterised for the recipe). Per case: the mean angle between
// neighbouring faces' normals (roughness, 0 = a plane), Dice and mean distance against the label,
// the model's angles and its volume against the reconstruction's.
//   ra-benchmark-smoothness [--check] [DATA]
// With --check the exit status is 1 where fairing left ours as rough as before, or (on the real
// scans' organs) rougher than the recipe, or where ours leaves the bounds
// (angles [30, 120], volume within 1%, Dice >= 0.97, 0.95 under 100 ml, or no more than 0.01 below
// the unfaired model's where that is less).
#include "RABenchmarkRun.h"
#include "RASlicerRecipe.h"
#include "RASurfaceFidelity.h"
#include "vtkRAAbdominalPhantomSource.h"
#include "vtkRAContourSchema.h"
#include "vtkRAContoursToLabelMap.h"
#include "vtkRAMedicalImageReader.h"
#include "vtkRAMeshQuality.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkQuadricDecimation.h"
#include "vtkXMLPolyDataReader.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <unistd.h>

namespace
{
/// In-plane pixel of the label map an RT Structure Set ROI is rasterised on for the recipe, mm.
constexpr double RasterPixel = 1.0;
/// The fidelity bounds: Dice against the label, for organs of at least SmallOrgan ml and below.
constexpr double LargeOrganDice = 0.97, SmallOrganDice = 0.95, SmallOrgan = 100.0;
/// How much Dice the fairing may cost where the unfaired model is below the bound already.
constexpr double DiceGiveOnHardCases = 0.01;

struct Case
{
  std::string Name;
  std::vector<std::string> Source; ///< build's options naming the organ
  std::string Labels;              ///< the label map the recipe and Dice use
  int Label = 1;
  /// A real scan's organ (shared data), where --check holds ours to the recipe's smoothness; the
  /// phantom's are printed (at one face count an isotropic mesh of a thin tube cannot be as
  /// smooth as the recipe's long triangles along it).
  bool Real = true;
};

vtkSmartPointer<vtkPolyData> ReadMesh(const std::string& path)
{
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  return reader->GetOutput();
}

vtkSmartPointer<vtkImageData> ReadImage(const std::string& path)
{
  vtkNew<vtkRAMedicalImageReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  return reader->GetOutput();
}

/// An empty label map holding \a contours on its k planes, RasterPixel in-plane, then the
/// contours written into it.
vtkSmartPointer<vtkImageData> Rasterise(vtkPolyData* contours)
{
  double b[6];
  contours->GetBounds(b);
  const double gap = vtkRAContourSchema::MedianSliceGap(contours);
  vtkNew<vtkImageData> empty;
  const double margin = 3 * RasterPixel;
  empty->SetOrigin(b[0] - margin, b[2] - margin, b[4]);
  empty->SetSpacing(RasterPixel, RasterPixel, gap);
  empty->SetDimensions(static_cast<int>((b[1] - b[0] + 2 * margin) / RasterPixel) + 1,
    static_cast<int>((b[3] - b[2] + 2 * margin) / RasterPixel) + 1,
    static_cast<int>(std::lround((b[5] - b[4]) / gap)) + 1);
  empty->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  empty->GetPointData()->GetScalars()->Fill(0);
  vtkNew<vtkRAContoursToLabelMap> raster;
  raster->SetInputData(empty);
  raster->SetContoursData(contours);
  raster->Update();
  auto out = vtkSmartPointer<vtkImageData>::New();
  out->DeepCopy(raster->GetOutput());
  return out;
}

struct Measures
{
  double Roughness = 0, Dice = 0, Distance = 0, MinAngle = 0, MaxAngle = 0, Volume = 0;
  vtkIdType Faces = 0;
};

Measures Measure(vtkPolyData* mesh, vtkImageData* labels, int label)
{
  vtkNew<vtkRAMeshQuality> quality;
  quality->SetInputData(mesh);
  quality->ComputeSelfIntersectionsOff();
  quality->Update();
  const ratest::Fidelity f = ratest::Compare(mesh, labels, label);
  return { quality->GetMeanNormalDeviation(),
    f.Dice,
    f.MeanDistance,
    quality->GetMinimumAngle(),
    quality->GetMaximumAngle(),
    quality->GetVolume() / 1000.0,
    quality->GetNumberOfTriangles() };
}

/// The recipe's surface, decimated to \a faces (vtkQuadricDecimation, as a Slicer user would).
vtkSmartPointer<vtkPolyData> RecipeAt(vtkImageData* labels, int label, vtkIdType faces)
{
  vtkSmartPointer<vtkPolyData> full = rabench::SlicerRecipe(labels, label);
  const vtkIdType n = full->GetNumberOfPolys();
  if (n <= faces)
  {
    return full;
  }
  vtkNew<vtkQuadricDecimation> decimate;
  decimate->SetInputData(full);
  decimate->SetTargetReduction(1.0 - static_cast<double>(faces) / static_cast<double>(n));
  decimate->VolumePreservationOn();
  decimate->Update();
  return decimate->GetOutput();
}
}

int main(int argc, char* argv[])
{
  bool check = false;
  std::string data = RA_DATA_DIR;
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    if (a == "--check")
    {
      check = true;
    }
    else
    {
      data = a;
    }
  }
  const std::filesystem::path work = std::filesystem::temp_directory_path() /
    ("ra-benchmark-smoothness-" + std::to_string(getpid()));
  std::filesystem::create_directories(work);
  const std::string tool = RA_TOOL;
  rabench::RunChild(
    { tool, "phantom", "--output", (work / "phantom").string() }, (work / "phantom.log").string());

  std::vector<Case> cases;
  const std::string ts = data + "/totalseg-abdomen-3mm/";
  if (std::filesystem::exists(ts + "liver.nii.gz"))
  {
    cases.push_back({ "TS liver", { "--labels", ts + "liver.nii.gz" }, ts + "liver.nii.gz", 1 });
    cases.push_back({ "TS gallbladder",
      { "--labels", ts + "gallbladder.nii.gz" },
      ts + "gallbladder.nii.gz",
      1 });
  }
  const std::string phantom = (work / "phantom" / "labels.nii.gz").string();
  for (int label = 1; label < vtkRAAbdominalPhantomSource::NumberOfLabels; ++label)
  {
    cases.push_back({ std::string("phantom ") + vtkRAAbdominalPhantomSource::GetLabelName(label),
      { "--labels", phantom, "--label", std::to_string(label) },
      phantom,
      label,
      false });
  }
  const std::string rt = data + "/rtstruct-pancreas-ct-cb-001/rtstruct.dcm";
  const std::string breast = data + "/dicompyler-breast-rtss/rtss.dcm";
  for (const auto& [file, roi] : { std::pair{ rt, std::string("Stomach_duo_planCT") },
         std::pair{ breast, std::string("Heart") } })
  {
    if (std::filesystem::exists(file))
    {
      cases.push_back({ "RT " + roi, { "--rtstruct", file, "--roi", roi }, "", 1 });
    }
  }

  std::printf(
    "Smoothness: the mean angle between neighbouring faces' normals (degrees; 0 = flat),\n"
    "ours (faired within half the slice gap; and with --no-fairing) beside the Slicer\n"
    "recipe decimated to our face count; Dice and mean distance (mm) against the label\n"
    "(RT ROIs: rasterised at %.0f mm); our angles and volume against the reconstruction.\n\n",
    RasterPixel);
  std::printf(
    "| case | faces | rough ours | unfaired | recipe | Dice ours | unfaired | recipe | dist "
    "ours | unfaired | recipe | angles ours | volume vs recon |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  int failures = 0;
  for (size_t i = 0; i < cases.size(); ++i)
  {
    const Case& c = cases[i];
    Measures m[2];
    double volumeChange = 0;
    std::vector<std::string> dirs;
    for (int unfaired = 0; unfaired < 2; ++unfaired)
    {
      const std::string dir = (work / (std::to_string(i) + (unfaired ? "-plain" : ""))).string();
      std::vector<std::string> args = { tool, "build" };
      args.insert(args.end(), c.Source.begin(), c.Source.end());
      args.insert(args.end(), { "--output", dir });
      if (unfaired)
      {
        args.push_back("--no-fairing");
      }
      rabench::RunChild(args, dir + ".log");
      dirs.push_back(dir);
    }
    vtkSmartPointer<vtkImageData> labels;
    if (!c.Labels.empty())
    {
      labels = ReadImage(c.Labels);
    }
    else
    {
      labels = Rasterise(ReadMesh(dirs[0] + "/contours.vtp"));
    }
    for (int k = 0; k < 2; ++k)
    {
      vtkSmartPointer<vtkPolyData> model = ReadMesh(dirs[k] + "/model.vtp");
      if (model->GetNumberOfPolys() == 0)
      {
        std::printf("| %s | build failed (%s.log.err) |\n", c.Name.c_str(), dirs[k].c_str());
        ++failures;
        continue;
      }
      m[k] = Measure(model, labels, c.Label);
    }
    if (m[0].Faces == 0 || m[1].Faces == 0)
    {
      continue;
    }
    std::ifstream report(dirs[0] + "/report.json");
    const nlohmann::json r = nlohmann::json::parse(report);
    const double reconstruction = r["stages"][1]["volume_ml"].get<double>();
    volumeChange = 100.0 * (m[0].Volume / reconstruction - 1.0);
    const Measures recipe = Measure(RecipeAt(labels, c.Label, m[0].Faces), labels, c.Label);
    std::printf(
      "| %s | %lld | %.2f | %.2f | %.2f | %.4f | %.4f | %.4f | %.3f | %.3f | %.3f | [%.1f, %.1f] "
      "| %+.2f%% |\n",
      c.Name.c_str(),
      static_cast<long long>(m[0].Faces),
      m[0].Roughness,
      m[1].Roughness,
      recipe.Roughness,
      m[0].Dice,
      m[1].Dice,
      recipe.Dice,
      m[0].Distance,
      m[1].Distance,
      recipe.Distance,
      m[0].MinAngle,
      m[0].MaxAngle,
      volumeChange);
    const double bound = m[0].Volume < SmallOrgan ? SmallOrganDice : LargeOrganDice;
    const bool faithful = m[0].Dice >= std::min(bound, m[1].Dice - DiceGiveOnHardCases);
    const bool smooth =
      m[0].Roughness < m[1].Roughness && (!c.Real || m[0].Roughness <= recipe.Roughness);
    const bool ok = smooth && faithful && m[0].MinAngle >= 30.0 && m[0].MaxAngle <= 120.0 &&
      std::abs(volumeChange) <= 1.0;
    if (!ok)
    {
      ++failures;
      std::fprintf(stderr, "ra-benchmark-smoothness: %s is out of bounds\n", c.Name.c_str());
    }
  }
  std::error_code ec;
  std::filesystem::remove_all(work, ec);
  return check && failures > 0 ? 1 : 0;
}

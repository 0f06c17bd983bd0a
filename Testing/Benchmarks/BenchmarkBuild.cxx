// The paper's Table 1 beside `rapid-anatomy build` on the shared cases: per stage seconds, faces
// and angle range, the whole run's wall time and peak memory, and 3D Slicer's label-map recipe
// (flying edges + windowed sinc) on the same label in the same run. Each side runs in a child
// process so that its time and peak memory are its own.
//   ra-benchmark-build [--keep DIR]
#include "RABenchmarkInputs.h"
#include "RABenchmarkRun.h"
#include "RASlicerRecipe.h"
#include "vtkRAAbdominalPhantomSource.h"
#include "vtkRAMeshQuality.h"

#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPolyData.h"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include <unistd.h>

namespace
{
using rabench::InChild;
using rabench::Run;
using rabench::RunChild;
using rabench::SlicerRecipe;

/// Seconds, faces and angle range of one stage (faces < 0: not given).
struct Stage
{
  double Seconds = 0;
  long Faces = -1;
  double MinAngle = 0, MaxAngle = 0;
};

std::string Cell(const Stage& s)
{
  char text[96];
  if (s.Faces < 0)
  {
    std::snprintf(text, sizeof text, "%.3f s", s.Seconds);
  }
  else
  {
    std::snprintf(text,
      sizeof text,
      "%.3f s, %ld faces, [%.1f°, %.1f°]",
      s.Seconds,
      s.Faces,
      s.MinAngle,
      s.MaxAngle);
  }
  return text;
}

/// The paper's Table 1 (Core2 Duo, 2 GHz; segmentation in Matlab): the reconstruction's and the
/// mesh processing's (simplification and remeshing) figures of each dataset.
struct PaperRow
{
  const char* Dataset;
  const char* Segmentation;
  Stage Reconstruction, Processing;
};
const PaperRow Paper[] = {
  { "Gallbladder 1 (28 slices, 3 mm)",
    "7 min",
    { 0.770, 8544, 7.078, 151.841 },
    { 0.334, 4090, 34.791, 101.144 } },
  { "Liver 1 (59 slices, 3 mm)",
    "14.75 min",
    { 14.906, 101612, 1.169, 171.702 },
    { 2.683, 38700, 24.522, 113.935 } },
  { "Gallbladder 2 (24 slices, 3 mm)",
    "6 min",
    { 0.765, 7992, 4.482, 153.282 },
    { 0.290, 3944, 30.867, 112.547 } },
  { "Liver 2 (62 slices, 3 mm)",
    "15.5 min",
    { 15.593, 106446, 1.302, 168.530 },
    { 2.592, 41716, 25.878, 118.430 } },
  { "Gallbladder 3 (69 slices, 0.4 mm)",
    "17.25 min",
    { 3.391, 35478, 0.536, 167.318 },
    { 2.538, 2312, 25.845, 122.136 } },
  { "Liver 3 (306 slices, 0.4 mm)",
    "76.5 min",
    { 78.576, 507718, 0.226, 176.836 },
    { 14.112, 82892, 14.255, 148.309 } },
};

/// A stage of a build's report.json, by name (Seconds < 0: not in the report).
Stage StageOf(const nlohmann::json& report, const std::string& name)
{
  Stage s;
  s.Seconds = -1;
  if (report.is_discarded() || !report.contains("stages"))
  {
    return s;
  }
  for (const auto& stage : report["stages"])
  {
    if (stage.value("name", "") == name)
    {
      s.Seconds = stage.value("seconds", 0.0);
      s.Faces = stage.value("faces", -1L);
      if (stage.contains("min_angle") && stage["min_angle"].is_number())
      {
        s.MinAngle = stage["min_angle"].get<double>();
        s.MaxAngle = stage["max_angle"].get<double>();
      }
    }
  }
  return s;
}

/// The recipe's mesh on \a label of \a path: faces and angle range (untimed).
Stage RecipeMesh(const std::string& path, int label)
{
  vtkNew<vtkRAMeshQuality> quality;
  quality->SetInputData(SlicerRecipe(rabench::ReadImage(path), label));
  quality->SetComputeSelfIntersections(false);
  quality->Update();
  Stage s;
  s.Faces = static_cast<long>(quality->GetNumberOfTriangles());
  s.MinAngle = quality->GetMinimumAngle();
  s.MaxAngle = quality->GetMaximumAngle();
  return s;
}

} // namespace

int main(int argc, char** argv)
{
  std::string keep;
  for (int i = 1; i + 1 < argc; ++i)
  {
    if (std::string(argv[i]) == "--keep")
    {
      keep = argv[++i];
    }
  }
  const std::filesystem::path work = keep.empty()
    ? std::filesystem::temp_directory_path() / ("ra-benchmark-build-" + std::to_string(getpid()))
    : std::filesystem::path(keep);
  std::filesystem::create_directories(work);

  struct Case
  {
    std::string Name, Path;
    int Label;
  };
  std::vector<Case> cases;
  const std::string data = RA_DATA_DIR;
  for (const char* organ : { "liver", "gallbladder" })
  {
    const std::string path = data + "/totalseg-abdomen-3mm/" + organ + ".nii.gz";
    if (std::filesystem::exists(path))
    {
      cases.push_back({ std::string("TotalSegmentator ") + organ + ", 3 mm slices", path, 1 });
    }
  }
  const std::string thick =
    rabench::WritePhantomLabels((work / "phantom-60.nii.gz").string(), 60, 3.0);
  const std::string thin =
    rabench::WritePhantomLabels((work / "phantom-300.nii.gz").string(), 300, 0.6);
  cases.push_back(
    { "phantom liver, 512x512 x 60 slices of 3 mm", thick, vtkRAAbdominalPhantomSource::Liver });
  cases.push_back(
    { "phantom liver, 512x512 x 300 slices of 0.6 mm", thin, vtkRAAbdominalPhantomSource::Liver });
  cases.push_back({ "phantom gallbladder, 512x512 x 300 slices of 0.6 mm",
    thin,
    vtkRAAbdominalPhantomSource::Gallbladder });
  const std::string frog = data + "/frog-tissue/frogtissue.mhd";
  if (std::filesystem::exists(frog))
  {
    for (int label = 1; label <= 15; ++label)
    {
      cases.push_back({ "frog organ " + std::to_string(label) + ", 500x470 x 136", frog, label });
    }
  }

  std::printf(
    "The paper's Table 1 beside ours. Ours: rapid-anatomy build with its defaults, a child "
    "process on %u cores (stage seconds from its report.json; reconstruction = contours + "
    "reconstruction, mesh processing = simplification + remeshing with its fairing; the "
    "last column the whole run, reading and exports included). Peer: 3D Slicer's recipe "
    "(flying edges + windowed sinc) on the same label, reading included, a child process.\n\n",
    std::thread::hardware_concurrency());
  std::printf(
    "| case | method | segmentation | reconstruction | mesh processing | whole run: s, peak "
    "MB |\n");
  std::printf("|---|---|---|---|---|---|\n");
  for (const PaperRow& row : Paper)
  {
    std::printf("| %s | paper (Core2 Duo, 2 GHz) | %s | %s | %s | — |\n",
      row.Dataset,
      row.Segmentation,
      Cell(row.Reconstruction).c_str(),
      Cell(row.Processing).c_str());
  }
  int index = 0;
  double ourTotal = 0, recipeTotal = 0;
  for (const Case& c : cases)
  {
    const std::string out = (work / ("build-" + std::to_string(index++))).string();
    const Run ours = RunChild(
      { RA_TOOL, "build", "--labels", c.Path, "--label", std::to_string(c.Label), "--output", out },
      out + ".log");
    std::ifstream in(out + "/report.json");
    const nlohmann::json report = nlohmann::json::parse(in, nullptr, false);
    Stage reconstruction = StageOf(report, "reconstruction");
    reconstruction.Seconds += StageOf(report, "contours").Seconds;
    const Stage simplification = StageOf(report, "simplification");
    Stage processing = StageOf(report, "remeshing");
    processing.Seconds += simplification.Seconds;
    ourTotal += ours.Seconds;
    if (ours.Status == 0 && processing.Faces >= 0)
    {
      std::printf("| %s | RapidAnatomy build | — | %s | %s | %.2f, %.0f |\n",
        c.Name.c_str(),
        Cell(reconstruction).c_str(),
        Cell(processing).c_str(),
        ours.Seconds,
        ours.PeakMB);
    }
    else
    {
      std::printf("| %s | RapidAnatomy build (exit %d: %s.err) | — | — | — | %.2f, %.0f |\n",
        c.Name.c_str(),
        ours.Status,
        (out + ".log").c_str(),
        ours.Seconds,
        ours.PeakMB);
    }
    const std::string path = c.Path;
    const int label = c.Label;
    const Run recipe = InChild([&]() { SlicerRecipe(rabench::ReadImage(path), label); });
    Stage mesh = RecipeMesh(path, label);
    mesh.Seconds = recipe.Seconds;
    recipeTotal += recipe.Seconds;
    std::printf("| %s | Slicer recipe (FE + sinc) | — | — | %s | %.2f, %.0f |\n",
      c.Name.c_str(),
      Cell(mesh).c_str(),
      recipe.Seconds,
      recipe.PeakMB);
    std::fflush(stdout);
  }
  std::printf(
    "\nAll %zu cases: ours %.1f s, the recipe %.1f s.\n", cases.size(), ourTotal, recipeTotal);
  if (keep.empty())
  {
    std::error_code ec;
    std::filesystem::remove_all(work, ec);
  }
  return 0;
}

// Whole scenes: `rapid-anatomy scene` (every organ of a label map, on every core, contacts
// included) beside 3D Slicer's label-map recipe (vtkDiscreteFlyingEdges3D + windowed sinc, per
// label, one after another, as Slicer's segmentation export runs) on the same label maps, in one
// run. Each side runs in a child process so that its time and peak memory are its own; the
// recipe's meshes are then measured for crossings between organs with vtkRAOrganContacts.
//   ra-benchmark-scene [--keep DIR] [--frog]   (--frog adds the frog's 23 labels, 500 x 470 x 136)
#include "RABenchmarkInputs.h"
#include "RABenchmarkRun.h"
#include "RASlicerRecipe.h"
#include "vtkRAOrganContacts.h"

#include "vtkCompositeDataSet.h"
#include "vtkDataArray.h"
#include "vtkDiscreteFlyingEdges3D.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkTriangleFilter.h"
#include "vtkWindowedSincPolyDataFilter.h"

#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <set>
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

std::set<int> Labels(vtkImageData* image)
{
  std::set<int> present;
  vtkDataArray* s = image->GetPointData()->GetScalars();
  for (vtkIdType i = 0; i < s->GetNumberOfTuples(); ++i)
  {
    present.insert(static_cast<int>(s->GetTuple1(i)));
  }
  present.erase(0);
  return present;
}

/// The recipe on every label, in a child: seconds and peak MB (the parent makes the meshes again,
/// untimed, to count their crossings).
Run RecipeChild(const std::string& path)
{
  return InChild(
    [&]()
    {
      vtkSmartPointer<vtkImageData> labels = rabench::ReadImage(path);
      for (int label : Labels(labels))
      {
        SlicerRecipe(labels, label);
      }
    });
}

long long RecipeCrossings(const std::string& path, int& pairs)
{
  vtkSmartPointer<vtkImageData> labels = rabench::ReadImage(path);
  vtkNew<vtkMultiBlockDataSet> blocks;
  for (int label : Labels(labels))
  {
    vtkSmartPointer<vtkPolyData> mesh = SlicerRecipe(labels, label);
    if (mesh->GetNumberOfPolys() == 0)
    {
      continue;
    }
    const unsigned int b = blocks->GetNumberOfBlocks();
    blocks->SetBlock(b, mesh);
    blocks->GetMetaData(b)->Set(vtkCompositeDataSet::NAME(), std::to_string(label).c_str());
  }
  vtkNew<vtkRAOrganContacts> contacts;
  contacts->SetInputData(blocks);
  contacts->SeparateOff();
  contacts->Update();
  long long crossing = 0;
  pairs = 0;
  for (const auto& c : contacts->GetContacts())
  {
    crossing += c.CrossingBefore;
    pairs += c.CrossingBefore > 0;
  }
  return crossing;
}
} // namespace

int main(int argc, char** argv)
{
  std::string keep;
  bool frog = false; // the frog's 23 labels take a quarter of an hour: only when asked
  for (int i = 1; i < argc; ++i)
  {
    if (std::string(argv[i]) == "--keep" && i + 1 < argc)
    {
      keep = argv[++i];
    }
    else if (std::string(argv[i]) == "--frog")
    {
      frog = true;
    }
  }
  const std::filesystem::path work = keep.empty()
    ? std::filesystem::temp_directory_path() / ("ra-benchmark-scene-" + std::to_string(getpid()))
    : std::filesystem::path(keep);
  std::filesystem::create_directories(work);

  struct Case
  {
    std::string Name, Path, Names;
  };
  // The phantom at a modern scanner's sampling: 512 x 512 x 200, 0.75 mm pixels, 1.5 mm slices.
  std::vector<Case> cases = { { "phantom 512x512x200",
    rabench::WritePhantomLabels((work / "phantom-512.nii.gz").string(), 200, 1.5),
    "" } };
  const std::string data = RA_DATA_DIR;
  const std::string ts = data + "/totalseg-abdomen-3mm-small/labels.nii.gz";
  if (std::filesystem::exists(ts))
  {
    cases.push_back({ "TotalSegmentator 122x101x30", ts, "totalsegmentator" });
  }
  const std::string frogMap = data + "/frog-tissue/frogtissue.mhd";
  if (frog && std::filesystem::exists(frogMap))
  {
    cases.push_back({ "frog 500x470x136", frogMap, "" });
  }

  std::printf("Scenes: every organ of a label map. Ours: rapid-anatomy scene (organs on %u cores, "
              "contacts included), a child process; peer: 3D Slicer's recipe (flying edges + "
              "windowed sinc, each label in turn), a child process. Peak MB: the child's.\n\n",
    std::thread::hardware_concurrency());
  std::printf("| case | method | organs | seconds | peak MB | slowest organ (s) | crossing pairs "
              "between organs |\n");
  std::printf("|---|---|---|---|---|---|---|\n");
  int index = 0;
  for (const Case& c : cases)
  {
    const std::string out = (work / ("scene-" + std::to_string(index++))).string();
    std::vector<std::string> args = { RA_TOOL, "scene", "--labels", c.Path, "--output", out };
    if (!c.Names.empty())
    {
      args.insert(args.end(), { "--names", c.Names });
    }
    const Run ours = RunChild(args, out + ".json");
    std::ifstream in(out + "/report.json");
    const nlohmann::json report = nlohmann::json::parse(in, nullptr, false);
    int built = 0, failed = 0;
    std::string slowest;
    double slowestSeconds = 0;
    long long after = 0, before = 0;
    if (!report.is_discarded())
    {
      for (const auto& organ : report["organs"])
      {
        if (organ["status"] != "built")
        {
          ++failed;
          continue;
        }
        ++built;
        double seconds = 0;
        for (const auto& stage : organ["stages"])
        {
          if (stage.value("name", "") != "contacts" && stage.value("name", "") != "export")
          {
            seconds += stage.value("seconds", 0.0);
          }
        }
        if (seconds > slowestSeconds)
        {
          slowestSeconds = seconds;
          slowest = organ["name"].get<std::string>();
        }
      }
      for (const auto& contact : report["contacts"])
      {
        before += contact["before"]["crossing_pairs"].get<long long>();
        after += contact["after"]["crossing_pairs"].get<long long>();
      }
    }
    std::printf("| %s | RapidAnatomy scene (exit %d) | %d built, %d failed | %.2f | %.0f | %s "
                "(%.2f) | %lld (%lld before the contacts) |\n",
      c.Name.c_str(),
      ours.Status,
      built,
      failed,
      ours.Seconds,
      ours.PeakMB,
      slowest.c_str(),
      slowestSeconds,
      after,
      before);
    const Run recipe = RecipeChild(c.Path);
    int pairs = 0;
    const long long crossing = RecipeCrossings(c.Path, pairs);
    std::printf(
      "| %s | Slicer recipe (FE + sinc) | %zu | %.2f | %.0f | — | %lld (%d pairs of organs) |\n",
      c.Name.c_str(),
      Labels(rabench::ReadImage(c.Path)).size(),
      recipe.Seconds,
      recipe.PeakMB,
      crossing,
      pairs);
    std::fflush(stdout);
  }
  if (keep.empty())
  {
    std::error_code ec;
    std::filesystem::remove_all(work, ec);
  }
  return 0;
}

// rapid-anatomy scene: every organ of a label map or RT Structure Set as one patient. Organs are
// built side by side (`build`'s pipeline each), then moved apart where they interpenetrate
// (vtkRAOrganContacts), and written as one folder per organ plus the scene's glTF, OBJ, report
// and page.
#include "RACommand.h"

#include "vtkRALabelMapIslands.h"
#include "vtkRAModelExporter.h"
#include "vtkRAOrganContacts.h"
#include "vtkRAParallel.h"
#include "vtkRARTStructReader.h"
#include "vtkRATotalSegmentatorClasses.h"

#include "vtkCompositeDataSet.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkIntArray.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <exception>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <memory>
#include <mutex>
#include <numeric>
#include <set>
#include <sstream>
#include <thread>

namespace ra
{
namespace
{
using Clock = std::chrono::steady_clock;

double Since(Clock::time_point t0)
{
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

struct SceneOptions
{
  std::string Labels, RTStruct, Names, CT, Output;
  std::vector<std::string> Organs, ROIs;
  ReconstructionOptions Reconstruction;
  vtkIdType TargetFaces = 30000;
  double EdgeLength = 0;
  bool GradeByCurvature = false;
  bool NoFairing = false;
  int TextureMapping = 0;
  double MinIslandMl = vtkNew<vtkRALabelMapIslands>()->GetMinimumIslandVolume();
  bool KeepIslands = false;
  int Jobs = 0;
};

/// One organ of the scene, from its choice to its model.
struct OrganJob
{
  std::string Name, Folder;
  int Label = -1; ///< label value (label maps) or ROI number (RT structures)
  long long Voxels = 0;
  BuildInput Input;
  BuiltModel Built;
  vtkSmartPointer<vtkPolyData> Remeshed; ///< the model before the contacts moved it
  std::string Error;                     ///< empty when built
};

std::string Lower(std::string s)
{
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

/// The scene page's title: the source file with its folder ("phantom/labels.nii.gz"), which
/// tells one patient's scene from another's where file names alone ("labels") would not.
std::string SceneTitle(const std::string& source)
{
  const std::filesystem::path path = std::filesystem::absolute(source).lexically_normal();
  const std::string folder = path.parent_path().filename().string();
  return (folder.empty() ? "" : folder + "/") + path.filename().string();
}

/// Names compare without case, with spaces, dashes and underscores alike.
std::string NameKey(const std::string& name)
{
  std::string key = Lower(name);
  std::replace_if(
    key.begin(), key.end(), [](char c) { return c == ' ' || c == '-'; }, '_');
  return key;
}

/// The label value -> name table: --names (a JSON file, or "totalsegmentator"), else a
/// labels.json beside the label map (as `phantom` writes it), else none.
std::map<int, std::string> LoadNames(const std::string& names, const std::string& labelMap)
{
  std::string path = names, text;
  if (Lower(names) == "totalsegmentator")
  {
    text = RATotalSegmentatorClasses;
    path = "the built-in totalsegmentator table";
  }
  else
  {
    if (path.empty())
    {
      const std::filesystem::path beside =
        std::filesystem::path(labelMap).parent_path() / "labels.json";
      std::error_code ec;
      if (!std::filesystem::is_regular_file(beside, ec))
      {
        return {};
      }
      path = beside.string();
    }
    std::ifstream in(path);
    if (!in)
    {
      throw CommandError(path + ": cannot read the names table");
    }
    std::ostringstream s;
    s << in.rdbuf();
    text = s.str();
  }
  nlohmann::json table = nlohmann::json::parse(text, nullptr, false);
  if (table.is_object() && table.contains("labels") && table["labels"].is_object())
  {
    table = table["labels"];
  }
  if (!table.is_object())
  {
    throw CommandError(path + ": not a names table (a JSON object {\"1\": \"liver\", ...})");
  }
  std::map<int, std::string> out;
  for (const auto& [key, value] : table.items())
  {
    std::size_t used = 0;
    int label = 0;
    try
    {
      label = std::stoi(key, &used);
    }
    catch (const std::exception&)
    {
      used = 0;
    }
    if (used != key.size() || !value.is_string() || value.get<std::string>().empty())
    {
      throw CommandError(path + ": entry \"" + key + "\" is not a label value with a name");
    }
    out[label] = value.get<std::string>();
  }
  return out;
}

/// Voxels of each label value present (0 left out).
std::map<int, long long> LabelsPresent(vtkImageData* labels)
{
  std::map<int, long long> present;
  vtkDataArray* scalars = labels->GetPointData()->GetScalars();
  const vtkIdType n = scalars->GetNumberOfTuples();
  std::vector<long long> small(256, 0);
  for (vtkIdType i = 0; i < n; ++i)
  {
    const double v = scalars->GetTuple1(i);
    const long long value = static_cast<long long>(v);
    if (value >= 0 && value < 256)
    {
      ++small[value];
    }
    else
    {
      ++present[static_cast<int>(value)];
    }
  }
  for (int v = 1; v < 256; ++v)
  {
    if (small[v])
    {
      present[v] = small[v];
    }
  }
  present.erase(0);
  return present;
}

/// Folder of an organ: its name, spaces (and anything a path cannot hold) as underscores.
std::string FolderName(const std::string& name)
{
  std::string folder;
  for (char c : name)
  {
    folder += (std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '.') ? c : '_';
  }
  return folder.empty() || folder == "." || folder == ".." ? "organ" : folder;
}

/// The organs a label map asks for: every label present, or those --organs names.
std::vector<OrganJob> ChooseLabels(const std::map<int, long long>& present,
  const std::map<int, std::string>& names,
  const std::vector<std::string>& chosen,
  nlohmann::json& failures)
{
  auto nameOf = [&](int label)
  {
    const auto it = names.find(label);
    return it != names.end() ? it->second : "label_" + std::to_string(label);
  };
  std::vector<int> labels;
  if (chosen.empty())
  {
    for (const auto& [label, voxels] : present)
    {
      labels.push_back(label);
    }
  }
  for (const std::string& want : chosen)
  {
    int found = -1;
    std::size_t used = 0;
    try
    {
      found = std::stoi(want, &used);
    }
    catch (const std::exception&)
    {
      used = 0;
    }
    if (used != want.size())
    {
      found = -1;
      for (const auto& [label, voxels] : present)
      {
        if (NameKey(nameOf(label)) == NameKey(want))
        {
          found = label;
        }
      }
      if (found < 0)
      {
        for (const auto& [label, name] : names)
        {
          if (NameKey(name) == NameKey(want))
          {
            found = label;
          }
        }
      }
    }
    if (found < 0)
    {
      failures.push_back({ { "organ", want }, { "error", "no organ of that name or value" } });
    }
    else if (!present.count(found))
    {
      failures.push_back({ { "organ", want },
        { "label", found },
        { "error", "label " + std::to_string(found) + " is not in the label map" } });
    }
    else if (std::find(labels.begin(), labels.end(), found) == labels.end())
    {
      labels.push_back(found);
    }
  }
  std::vector<OrganJob> jobs;
  for (int label : labels)
  {
    OrganJob job;
    job.Label = label;
    job.Name = nameOf(label);
    job.Voxels = present.at(label);
    jobs.push_back(job);
  }
  return jobs;
}

/// The ROIs of an RT Structure Set with contours: every one, or those --rois names.
std::vector<OrganJob> ChooseROIs(const std::string& path,
  const std::vector<std::string>& chosen,
  nlohmann::json& failures)
{
  vtkNew<vtkRARTStructReader> reader;
  reader->SetFileName(path.c_str());
  // Listing needs the header pass only; no ROI is chosen.
  reader->UpdateInformation();
  if (reader->GetNumberOfROIs() == 0)
  {
    throw CommandError(path + ": not an RT Structure Set, or one that lists no ROIs");
  }
  std::vector<OrganJob> jobs;
  std::set<std::string> wanted;
  for (const std::string& roi : chosen)
  {
    wanted.insert(NameKey(roi));
  }
  std::set<std::string> seen;
  for (int i = 0; i < reader->GetNumberOfROIs(); ++i)
  {
    const std::string name = reader->GetROINameByIndex(i);
    const std::string number = std::to_string(reader->GetROINumberByIndex(i));
    const bool asked = wanted.count(NameKey(name)) || wanted.count(number);
    if (!chosen.empty() && !asked)
    {
      continue;
    }
    seen.insert(NameKey(name));
    seen.insert(number);
    if (reader->GetROIContourCount(i) == 0)
    {
      std::cerr << "rapid-anatomy: warning: " << path << ": ROI " << name
                << " has no contours; skipped\n";
      if (asked)
      {
        failures.push_back({ { "organ", name }, { "error", "the ROI has no contours" } });
      }
      continue;
    }
    OrganJob job;
    job.Name = name;
    job.Label = reader->GetROINumberByIndex(i);
    job.Voxels = reader->GetROIContourCount(i);
    jobs.push_back(job);
  }
  for (const std::string& roi : chosen)
  {
    if (!seen.count(NameKey(roi)))
    {
      failures.push_back({ { "organ", roi }, { "error", "no ROI of that name or number" } });
    }
  }
  return jobs;
}

/// The contacts table as HTML, for the scene's page.
std::string ContactsTable(const nlohmann::json& contacts)
{
  std::ostringstream html;
  html << "<h2>Contacts</h2><table id='contacts'><thead><tr><th>organ A</th><th>organ B</th>"
          "<th>crossing pairs before</th><th>vertices inside before</th><th>depth before mm</th>"
          "<th>crossing pairs</th><th>vertices inside</th><th>shared boundary points</th>"
          "<th>gap p95 mm</th><th>gap max mm</th></tr></thead><tbody>";
  for (const auto& c : contacts)
  {
    html << "<tr><td>" << c["organ_a"].get<std::string>() << "</td><td>"
         << c["organ_b"].get<std::string>() << "</td><td>" << c["before"]["crossing_pairs"]
         << "</td><td>" << c["before"]["vertices_inside"] << "</td><td>" << c["before"]["depth_mm"]
         << "</td><td>" << c["after"]["crossing_pairs"] << "</td><td>"
         << c["after"]["vertices_inside"] << "</td><td>" << c["shared_boundary_points"]
         << "</td><td>" << c["gap_p95_mm"] << "</td><td>" << c["gap_max_mm"] << "</td></tr>";
  }
  html << "</tbody></table>\n";
  return html.str();
}

/// The contacts' rows of the report.
nlohmann::json ContactRows(const std::vector<vtkRAOrganContacts::Contact>& contacts)
{
  nlohmann::json rows = nlohmann::json::array();
  for (const auto& c : contacts)
  {
    rows.push_back({ { "organ_a", c.OrganA },
      { "organ_b", c.OrganB },
      { "before",
        { { "crossing_pairs", c.CrossingBefore },
          { "vertices_inside", c.AInsideBBefore + c.BInsideABefore },
          { "a_inside_b", c.AInsideBBefore },
          { "b_inside_a", c.BInsideABefore },
          { "depth_mm", c.DepthBefore } } },
      { "after",
        { { "crossing_pairs", c.CrossingAfter },
          { "vertices_inside", c.AInsideBAfter + c.BInsideAAfter },
          { "a_inside_b", c.AInsideBAfter },
          { "b_inside_a", c.BInsideAAfter },
          { "depth_mm", c.DepthAfter } } },
      { "shared_boundary_points", c.SharedPoints },
      { "gap_mean_mm", c.GapMean },
      { "gap_p95_mm", c.GapP95 },
      { "gap_max_mm", c.GapMaximum },
      { "largest_move_a_mm", c.MoveA },
      { "largest_move_b_mm", c.MoveB } });
  }
  return rows;
}

/// The report's row of one organ: its stages and the last mesh stage's measures.
nlohmann::json OrganRow(const OrganJob& job)
{
  nlohmann::json row = { { "name", job.Name }, { "label", job.Label } };
  if (!job.Error.empty())
  {
    row["status"] = "failed";
    row["error"] = job.Error;
    return row;
  }
  const nlohmann::json& stages = job.Built.Report["stages"];
  const nlohmann::json& last =
    stages.back().value("name", "") == "export" ? stages[stages.size() - 2] : stages.back();
  row["status"] = "built";
  row["folder"] = job.Folder;
  row["stages"] = stages;
  for (const char* key : { "faces",
         "min_angle",
         "max_angle",
         "volume_ml",
         "components",
         "genus",
         "watertight",
         "self_intersections" })
  {
    row[key] = last.value(key, nlohmann::json());
  }
  return row;
}

/// One run of `scene`, in its stages: read and check everything, build the organs side by
/// side, separate them where they touch, write each organ's folder and the scene, report.
class SceneBuild
{
public:
  explicit SceneBuild(const SceneOptions& options)
    : O(options)
    , FromLabels(!options.Labels.empty())
    , Source(FromLabels ? options.Labels : options.RTStruct)
  {
  }

  /// The scene, written; what it falls short of (empty: nothing).
  std::string Run()
  {
    CheckOptions();
    // Everything is read and checked before anything is written.
    ReadOrgans();
    PrepareOutput();
    BuildOrgans();
    SeparateOrgans();
    WriteOrgansAndScene();
    WriteReport();
    return Shortfall();
  }

private:
  void CheckOptions() const
  {
    if (FromLabels == !O.RTStruct.empty())
    {
      throw CommandError("give either --labels FILE or --rtstruct FILE");
    }
    if (FromLabels && !O.ROIs.empty())
    {
      throw CommandError("--rois is for --rtstruct; choose labels with --organs");
    }
    if (!FromLabels && !O.Organs.empty())
    {
      throw CommandError("--organs is for --labels; choose ROIs with --rois");
    }
  }

  void ReadOrgans()
  {
    if (FromLabels)
    {
      ReadLabelMap();
    }
    else
    {
      Jobs = ChooseROIs(O.RTStruct, O.ROIs, Failures);
    }
    if (Jobs.empty())
    {
      throw CommandError(Source + ": none of the organs asked for is there" +
        (Failures.empty() ? ""
                          : " (" + Failures[0]["organ"].get<std::string>() + ": " +
              Failures[0]["error"].get<std::string>() + ")"));
    }
  }

  /// The label map (its islands dropped, unless kept), checked against the CT, and its organs.
  void ReadLabelMap()
  {
    const std::map<int, std::string> names = LoadNames(O.Names, O.Labels);
    Labels = ReadImage(O.Labels);
    if (Labels->GetPointData()->GetScalars()->GetNumberOfComponents() != 1)
    {
      throw CommandError(O.Labels + ": not a label map (more than one value per voxel)");
    }
    if (!O.CT.empty())
    {
      vtkSmartPointer<vtkImageData> ct = ReadImage(O.CT);
      int a[3], b[3];
      ct->GetDimensions(a);
      Labels->GetDimensions(b);
      if (a[0] != b[0] || a[1] != b[1] || a[2] != b[2])
      {
        throw CommandError(O.CT + ": the CT's grid (" + std::to_string(a[0]) + " x " +
          std::to_string(a[1]) + " x " + std::to_string(a[2]) + ") is not the label map's");
      }
    }
    if (!O.KeepIslands)
    {
      vtkNew<vtkRALabelMapIslands> clean;
      clean->SetInputData(Labels);
      clean->SetMinimumIslandVolume(O.MinIslandMl);
      Execute(clean, "dropping islands", O.Labels);
      Labels = clean->GetOutput();
      for (const auto& island : clean->GetIslands())
      {
        const auto name = names.find(island.Label);
        Islands.push_back({ { "label", island.Label },
          { "organ",
            island.Label == 0
              ? "background"
              : (name != names.end() ? name->second : "label_" + std::to_string(island.Label)) },
          { "voxels", island.Voxels },
          { "volume_ml", island.Volume },
          { "center_mm", { island.Center[0], island.Center[1], island.Center[2] } },
          { "became_label", island.BecameLabel } });
      }
    }
    const std::map<int, long long> present = LabelsPresent(Labels);
    if (present.empty())
    {
      throw CommandError(O.Labels + ": the label map holds no organ (every voxel is 0)");
    }
    Jobs = ChooseLabels(present, names, O.Organs, Failures);
  }

  /// The output folder, its files checked writable, and each organ's folder and input.
  void PrepareOutput()
  {
    MakeDirectory(O.Output);
    for (const char* file :
      { "/report.json", "/scene.glb", "/scene.obj", "/report.html", "/index.html" })
    {
      CheckOutputFile(O.Output + file);
    }
    std::set<std::string> folders;
    for (OrganJob& job : Jobs)
    {
      std::string folder = FolderName(job.Name);
      for (int k = 2; folders.count(folder); ++k)
      {
        folder = FolderName(job.Name) + "_" + std::to_string(k);
      }
      folders.insert(folder);
      job.Folder = folder;
      BuildInput& in = job.Input;
      in.Name = job.Name;
      in.Reconstruction = O.Reconstruction;
      in.TargetFaces = O.TargetFaces;
      in.EdgeLength = O.EdgeLength;
      in.GradeByCurvature = O.GradeByCurvature;
      in.Fairing = !O.NoFairing;
      in.HoldContacts = true;
      in.TextureMapping = O.TextureMapping;
      if (FromLabels)
      {
        // Each organ's own image object over the shared voxels: a pipeline writes into its
        // input's information, which organs built side by side must not do to one object.
        in.LabelMap = vtkSmartPointer<vtkImageData>::New();
        in.LabelMap->ShallowCopy(Labels);
        in.Label = job.Label;
        in.LabelSource = O.Labels;
      }
      else
      {
        in.RTStruct = O.RTStruct;
        in.ROI = job.Name;
      }
    }
  }

  /// The organs on every core, largest first, so that the last to finish are small ones. A
  /// failed organ leaves no folder behind.
  void BuildOrgans()
  {
    std::vector<std::size_t> order(Jobs.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(),
      order.end(),
      [&](std::size_t a, std::size_t b) { return Jobs[a].Voxels > Jobs[b].Voxels; });
    Threads = std::max(1,
      std::min<int>(O.Jobs > 0 ? O.Jobs : static_cast<int>(std::thread::hardware_concurrency()),
        static_cast<int>(Jobs.size())));
    std::mutex log;
    const auto t0 = Clock::now();
    ra::RunOnEveryCore(order,
      Threads,
      [&](std::size_t i)
      {
        OrganJob& job = Jobs[i];
        const ScopedOrganContext context(job.Name);
        const std::string dir = O.Output + "/" + job.Folder;
        try
        {
          job.Built = BuildSurfaces(job.Input, dir);
        }
        catch (const std::exception& e)
        {
          job.Error = e.what();
          std::error_code ec;
          std::filesystem::remove_all(dir, ec); // nothing half-written
          std::lock_guard<std::mutex> lock(log);
          std::cerr << "rapid-anatomy: error: " << job.Name << ": " << job.Error << "\n";
        }
      });
    BuildSeconds = Since(t0);
  }

  /// Contacts: label maps are disjoint, so their organs are moved apart; RT structures overlap
  /// on purpose (a PTV holds its GTV), so their overlaps are only reported.
  void SeparateOrgans()
  {
    const auto t0 = Clock::now();
    vtkNew<vtkMultiBlockDataSet> blocks;
    for (std::size_t i = 0; i < Jobs.size(); ++i)
    {
      if (!Jobs[i].Error.empty())
      {
        Failures.push_back(
          { { "organ", Jobs[i].Name }, { "label", Jobs[i].Label }, { "error", Jobs[i].Error } });
        continue;
      }
      vtkNew<vtkPolyData> model;
      model->ShallowCopy(Jobs[i].Built.Model);
      vtkNew<vtkFieldData> field;
      field->ShallowCopy(Jobs[i].Built.Model->GetFieldData());
      vtkNew<vtkIntArray> label;
      label->SetName("Label");
      label->InsertNextValue(Jobs[i].Label);
      field->AddArray(label);
      model->SetFieldData(field);
      const unsigned int b = blocks->GetNumberOfBlocks();
      blocks->SetBlock(b, model);
      blocks->GetMetaData(b)->Set(vtkCompositeDataSet::NAME(), Jobs[i].Name.c_str());
      Built.push_back(i);
    }
    if (!Built.empty())
    {
      vtkNew<vtkRAOrganContacts> separation;
      separation->SetInputData(0, blocks);
      if (FromLabels)
      {
        separation->SetInputData(1, Labels);
      }
      separation->SetSeparate(FromLabels);
      Execute(separation, "separating organs", Source);
      Separated = separation->GetSeparated();
      vtkMultiBlockDataSet* out = vtkMultiBlockDataSet::SafeDownCast(separation->GetOutput());
      for (std::size_t b = 0; b < Built.size(); ++b)
      {
        OrganJob& job = Jobs[Built[b]];
        vtkNew<vtkPolyData> model;
        model->ShallowCopy(vtkPolyData::SafeDownCast(out->GetBlock(static_cast<unsigned int>(b))));
        model->GetFieldData()->RemoveArray("Label");
        job.Remeshed = job.Built.Model;
        job.Built.Model = model;
      }
      Contacts = ContactRows(separation->GetContacts());
    }
    ContactSeconds = Since(t0);
  }

  /// Each organ's folder as `build` writes it, with the separated model and its measures; the
  /// scene's glTF, OBJ and page.
  void WriteOrgansAndScene()
  {
    const auto t0 = Clock::now();
    ra::RunOnEveryCore(Built,
      Threads,
      [&](std::size_t i)
      {
        OrganJob& job = Jobs[i];
        const ScopedOrganContext context(job.Name);
        nlohmann::json stage = {
          { "name", "contacts" }, { "seconds", ContactSeconds }, { "separated", FromLabels }
        };
        stage.update(DescribeMesh(job.Built.Model, job.Built.Reconstruction));
        job.Built.Report["stages"].push_back(stage);
        job.Built.Report["label"] = job.Label;
        WriteMesh(job.Remeshed, O.Output + "/" + job.Folder + "/surface_remeshed.vtp");
        WriteModel(job.Built, O.Output + "/" + job.Folder, job.Input.TextureMapping, false);
      });

    vtkNew<vtkRAModelExporter> exporter;
    for (std::size_t i : Built)
    {
      // Each organ as its own export textured it (texturing is the export's costly part).
      AddTexturedOrgan(
        exporter, Jobs[i].Built.Textured, Jobs[i].Name, FromLabels ? Jobs[i].Label : -1);
    }
    if (!Built.empty())
    {
      if (!exporter->WriteGLB((O.Output + "/scene.glb").c_str()) ||
        !exporter->WriteOBJ((O.Output + "/scene.obj").c_str()))
      {
        throw CommandError(O.Output + ": cannot write the scene's glTF or OBJ");
      }
      WriteScenePage(O.Output + "/scene.glb", O.Output + "/index.html", SceneTitle(Source));
    }
    ExportSeconds = Since(t0);
  }

  /// What makes the scene partial (empty: nothing): organs that failed, or organs of a label
  /// map that still cross.
  std::string Shortfall() const
  {
    std::vector<std::string> said;
    if (!Failures.empty())
    {
      said.push_back("some organs could not be built");
    }
    if (!Separated)
    {
      said.push_back("some organs still cross each other");
    }
    return said.empty() ? "" : said.size() == 1 ? said[0] : said[0] + " and " + said[1];
  }

  /// report.json (also printed) and report.html.
  void WriteReport()
  {
    nlohmann::json organs = nlohmann::json::array();
    for (const OrganJob& job : Jobs)
    {
      organs.push_back(OrganRow(job));
    }
    const int status = Shortfall().empty() ? 0 : PartialResult::ExitStatus;
    nlohmann::json report = { { "coordinate_system", "LPS" },
      { "input", Source },
      { "kind", FromLabels ? "labels" : "rtstruct" },
      { "organs", organs },
      { "contacts", Contacts },
      { "separated", Separated },
      { "islands_dropped", Islands },
      { "min_island_ml", O.KeepIslands ? 0.0 : O.MinIslandMl },
      { "failures", Failures },
      { "threads", Threads },
      { "seconds",
        { { "organs", BuildSeconds },
          { "contacts", ContactSeconds },
          { "export", ExportSeconds },
          { "total", Since(Start) } } },
      { "exit_status", status } };
    if (!O.CT.empty())
    {
      report["ct"] = O.CT;
    }
    WriteReportHtml();
    report["seconds"]["total"] = Since(Start);
    WriteJSON(report, O.Output + "/report.json");
    std::cout << report.dump(2) << std::endl;
  }

  /// report.html: the scene's picture and contacts table before each organ's section.
  void WriteReportHtml() const
  {
    std::vector<std::string> dirs;
    std::vector<std::pair<vtkPolyData*, std::string>> pictured;
    for (std::size_t i : Built)
    {
      dirs.push_back(O.Output + "/" + Jobs[i].Folder);
      pictured.emplace_back(Jobs[i].Built.Model, Jobs[i].Name);
    }
    std::ostringstream preface;
    preface << "<h2>Scene</h2><p>" << Built.size() << " organs from " << Source;
    if (!Failures.empty())
    {
      preface << "; " << Failures.size() << " could not be built (see report.json)";
    }
    preface << ".</p>";
    if (HasDisplay() && !pictured.empty())
    {
      preface << "<figure><img alt='scene' src='" << ScenePicture(pictured)
              << "'><figcaption>the whole scene</figcaption></figure>";
    }
    preface << ContactsTable(Contacts);
    if (!dirs.empty())
    {
      WriteReportPage(dirs, O.Output + "/report.html", preface.str());
    }
  }

  const SceneOptions& O;
  const Clock::time_point Start = Clock::now();
  const bool FromLabels;
  const std::string Source;
  vtkSmartPointer<vtkImageData> Labels;
  std::vector<OrganJob> Jobs;
  std::vector<std::size_t> Built; ///< the jobs that were built, in job order
  nlohmann::json Failures = nlohmann::json::array();
  nlohmann::json Islands = nlohmann::json::array();
  nlohmann::json Contacts = nlohmann::json::array();
  bool Separated = true;
  int Threads = 1;
  double BuildSeconds = 0, ContactSeconds = 0, ExportSeconds = 0;
};

std::string BuildScene(const SceneOptions& o)
{
  return SceneBuild(o).Run();
}
} // namespace

void AddSceneCommand(CLI::App& app)
{
  auto* cmd = app.add_subcommand("scene",
    "Build every organ of a label map or RT Structure Set as one patient: organs side by side "
    "on every core, moved apart where they interpenetrate; writes a folder per organ, "
    "scene.glb, scene.obj, report.json and report.html. Exit status 3: the scene is written "
    "but some organs failed or, from a label map, still cross each other (named in "
    "report.json)");
  auto o = std::make_shared<SceneOptions>();
  auto* labels =
    cmd->add_option("--labels", o->Labels, "Label map (NIfTI, NRRD, MetaImage, DICOM)");
  auto* rt = cmd->add_option("--rtstruct", o->RTStruct, "DICOM RT Structure Set file");
  labels->excludes(rt);
  cmd->add_option("--names",
    o->Names,
    "Label names: a JSON file {\"1\": \"liver\", ...} or 'totalsegmentator' (its v2 classes); "
    "default: labels.json beside the label map, else label_N");
  cmd->add_option("--organs", o->Organs, "Organs to build, by name or value (default: all)")
    ->delimiter(',');
  cmd
    ->add_option("--rois", o->ROIs, "ROIs to build, by name or number (default: all with contours)")
    ->delimiter(',');
  cmd->add_option("--ct", o->CT, "The CT the labels were drawn on (checked to share its grid)");
  cmd->add_option("--output,-o", o->Output, "Output folder (created if missing)")->required();
  AddReconstructionOptions(*cmd, o->Reconstruction);
  AddTextureMappingOption(*cmd, o->TextureMapping);
  cmd->add_option("--target-faces", o->TargetFaces, "Faces of each organ's model (default 30000)")
    ->check(CLI::Range(20, 100000000));
  cmd->add_option("--edge-length", o->EdgeLength, "Edge length in mm (overrides --target-faces)")
    ->check(CLI::PositiveNumber);
  cmd->add_flag("--grade-by-curvature", o->GradeByCurvature, "Shorter edges where surfaces curve");
  cmd->add_flag("--no-fairing", o->NoFairing, "Keep the slice terraces (see build --help)");
  cmd
    ->add_option("--min-island-ml",
      o->MinIslandMl,
      "Islands of a label smaller than this (ml) become the label around them; each label's "
      "largest island always stays")
    ->capture_default_str()
    ->check(CLI::NonNegativeNumber);
  cmd->add_flag("--keep-islands", o->KeepIslands, "Keep every island of every label");
  cmd->add_option("--jobs,-j", o->Jobs, "Organs built at once (default: one per core)")
    ->check(CLI::Range(1, 256));
  cmd->callback(
    [o]()
    {
      const std::string shortfall = BuildScene(*o);
      if (!shortfall.empty())
      {
        throw PartialResult(
          "the scene is written, but " + shortfall + " (see " + o->Output + "/report.json)");
      }
    });
}
}

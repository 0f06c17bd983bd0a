// rapid-anatomy report: the paper's Table 1 for one or more `build` outputs, as one
// self-contained HTML page (images embedded), readable offline.
#include "RACommand.h"

#include "vtkActor.h"
#include "vtkBase64Utilities.h"
#include "vtkCamera.h"
#include "vtkDoubleArray.h"
#include "vtkImageData.h"
#include "vtkImplicitPolyDataDistance.h"
#include "vtkLookupTable.h"
#include "vtkPNGWriter.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkRAAtomicFile.h"
#include "vtkRARealisticScene.h"
#include "vtkRAScenePageWriter.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkScalarBarActor.h"
#include "vtkTextProperty.h"
#include "vtkUnsignedCharArray.h"
#include "vtkVersion.h"
#include "vtkWindowToImageFilter.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>
#include <thread>

namespace ra
{
namespace
{
/// Text for the page: markup characters, both quotes included (attributes are single-quoted).
std::string Escape(const std::string& text)
{
  return vtkRAScenePageWriter::EscapeHTML(text);
}

std::string Number(const nlohmann::json& value, int precision)
{
  if (!value.is_number())
  {
    return value.is_boolean() ? (value.get<bool>() ? "yes" : "no") : "";
  }
  std::ostringstream s;
  s << std::fixed << std::setprecision(precision) << value.get<double>();
  return s.str();
}

/// One frame of \a renderer as a PNG data URI.
std::string Snapshot(vtkRenderer* renderer, int width, int height)
{
  vtkNew<vtkRenderWindow> window;
  window->OffScreenRenderingOn();
  window->SetSize(width, height);
  window->AddRenderer(renderer);
  window->Render();
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->ReadFrontBufferOff();
  vtkNew<vtkPNGWriter> png;
  png->SetInputConnection(grab->GetOutputPort());
  png->WriteToMemoryOn();
  png->Write();
  vtkUnsignedCharArray* bytes = png->GetResult();
  std::string encoded(4 * ((bytes->GetNumberOfValues() + 2) / 3) + 1, '\0');
  const unsigned long n = vtkBase64Utilities::Encode(bytes->GetPointer(0),
    static_cast<unsigned long>(bytes->GetNumberOfValues()),
    reinterpret_cast<unsigned char*>(&encoded[0]));
  encoded.resize(n);
  window->RemoveRenderer(renderer);
  return "data:image/png;base64," + encoded;
}

/// The model as the viewer shows it (bump, texture, soft shadows).
std::string ModelPicture(vtkPolyData* model, const std::string& organ)
{
  vtkNew<vtkRARealisticScene> scene;
  scene->AddOrgan(model, organ.c_str());
  scene->SetShading(vtkRARealisticScene::Bump);
  scene->SetTexturing(true);
  scene->SetShadows(vtkRARealisticScene::JitteredShadows);
  scene->ResetView();
  return Snapshot(scene->GetRenderer(), 480, 360);
}

/// The smallest of 1, 2, 2.5 and 5 times a power of ten at or above \a value (at least 0.01 mm):
/// a colour scale that ends just above the largest distance, at a round number.
double NiceCeiling(double value)
{
  const double smallest = 0.01; // mm: below, the scale's labels would read 0
  value = std::max(value, smallest);
  const double power = std::pow(10.0, std::floor(std::log10(value)));
  for (double step : { 1.0, 2.0, 2.5, 5.0 })
  {
    if (step * power >= value * (1 - 1e-9)) // a largest distance of 0.2 keeps 0.2, not 0.25
    {
      return step * power;
    }
  }
  return 10 * power;
}

/// The model coloured by its distance (mm) to the reconstructed surface.
std::string DistancePicture(vtkPolyData* model, vtkPolyData* reference, double& largest)
{
  vtkNew<vtkImplicitPolyDataDistance> distance;
  distance->SetInput(reference);
  vtkNew<vtkDoubleArray> values;
  values->SetName("distance_mm");
  values->SetNumberOfValues(model->GetNumberOfPoints());
  largest = 0;
  for (vtkIdType i = 0; i < model->GetNumberOfPoints(); ++i)
  {
    double p[3];
    model->GetPoint(i, p);
    const double d = std::abs(distance->EvaluateFunction(p));
    values->SetValue(i, d);
    largest = std::max(largest, d);
  }
  vtkNew<vtkPolyData> coloured;
  coloured->ShallowCopy(model);
  coloured->GetPointData()->SetScalars(values);
  const double top = NiceCeiling(largest);
  vtkNew<vtkLookupTable> colours;
  colours->SetHueRange(0.66, 0.0);
  colours->SetTableRange(0, top);
  colours->Build();
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(coloured);
  mapper->SetLookupTable(colours);
  mapper->SetScalarRange(0, top);
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  vtkNew<vtkScalarBarActor> bar;
  bar->SetLookupTable(colours);
  // A horizontal bar under the organ with upright, unshadowed black text at a fixed size: VTK's
  // defaults (white, italic, shadowed, squeezed into the bar's width) read badly on white.
  bar->SetTitle("distance to the reconstruction (mm)");
  bar->SetNumberOfLabels(5);
  bar->SetLabelFormat("%.3g");
  bar->SetOrientationToHorizontal();
  bar->SetPosition(0.15, 0.03);
  bar->SetWidth(0.7);
  bar->SetHeight(0.16);
  bar->UnconstrainedFontSizeOn();
  for (vtkTextProperty* text : { bar->GetTitleTextProperty(), bar->GetLabelTextProperty() })
  {
    text->SetColor(0.1, 0.1, 0.1);
    text->ItalicOff();
    text->BoldOff();
    text->ShadowOff();
    text->SetFontSize(14);
  }
  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(actor);
  renderer->AddActor2D(bar);
  renderer->SetBackground(1, 1, 1);
  vtkCamera* camera = renderer->GetActiveCamera();
  double c[3];
  model->GetCenter(c);
  camera->SetFocalPoint(c);
  camera->SetPosition(c[0], c[1] - 1000, c[2]);
  camera->SetViewUp(0, 0, 1);
  renderer->ResetCamera();
  return Snapshot(renderer, 480, 360);
}

/// An angle histogram (10-degree bins) as inline SVG: no rendering needed, crisp at any size.
std::string HistogramSVG(const nlohmann::json& bins)
{
  if (!bins.is_array() || bins.empty())
  {
    return "";
  }
  double most = 1;
  for (const auto& b : bins)
  {
    most = std::max(most, b.get<double>());
  }
  std::ostringstream s;
  const int w = 18 * 12, h = 60;
  s << "<svg xmlns='http://www.w3.org/2000/svg' width='" << w << "' height='" << h + 14
    << "' role='img'><title>corner angles, 10-degree bins</title>";
  for (std::size_t i = 0; i < bins.size(); ++i)
  {
    const double v = bins[i].get<double>();
    const double bh = v > 0 ? std::max(1.0, h * v / most) : 0.0;
    const bool bad = i < 3 || i >= 12; // outside [30, 120] degrees
    s << "<rect x='" << 12 * i << "' y='" << h - bh << "' width='11' height='" << bh << "' fill='"
      << (bad ? "#c0392b" : "#2e86c1") << "'><title>" << 10 * i << "-" << 10 * (i + 1) << "°: " << v
      << "</title></rect>";
  }
  s << "<text x='0' y='" << h + 12 << "' font-size='10'>0°</text><text x='" << w - 24 << "' y='"
    << h + 12 << "' font-size='10'>180°</text></svg>";
  return s.str();
}

std::string Machine()
{
  std::string cpu = "unknown CPU";
  std::ifstream info("/proc/cpuinfo");
  for (std::string line; std::getline(info, line);)
  {
    if (line.rfind("model name", 0) == 0)
    {
      cpu = line.substr(line.find(':') + 2);
      break;
    }
  }
  std::string memory;
  std::ifstream meminfo("/proc/meminfo");
  for (std::string line; std::getline(meminfo, line);)
  {
    if (line.rfind("MemTotal", 0) == 0)
    {
      std::istringstream in(line.substr(9));
      double kb = 0;
      in >> kb;
      std::ostringstream s;
      s << std::fixed << std::setprecision(1) << kb / 1048576.0 << " GiB";
      memory = s.str();
    }
  }
  std::string os = "Linux";
  std::ifstream release("/etc/os-release");
  for (std::string line; std::getline(release, line);)
  {
    if (line.rfind("PRETTY_NAME=", 0) == 0)
    {
      os = line.substr(13, line.size() - 14);
    }
  }
  std::ostringstream s;
  s << cpu << ", " << std::thread::hardware_concurrency() << " threads, " << memory << ", " << os
    << ", VTK " << vtkVersion::GetVTKVersion();
  return s.str();
}
}

bool HasDisplay()
{
  const char* display = std::getenv("DISPLAY");
  return display && *display;
}

std::string ScenePicture(const std::vector<std::pair<vtkPolyData*, std::string>>& organs)
{
  vtkNew<vtkRARealisticScene> scene;
  for (const auto& [mesh, name] : organs)
  {
    scene->AddOrgan(mesh, name.c_str());
  }
  scene->SetShading(vtkRARealisticScene::Bump);
  scene->SetTexturing(true);
  scene->SetShadows(vtkRARealisticScene::JitteredShadows);
  scene->ResetView();
  return Snapshot(scene->GetRenderer(), 960, 720);
}

nlohmann::json WriteReportPage(const std::vector<std::string>& dirs,
  const std::string& output,
  const std::string& preface)
{
  CheckOutputFile(output);
  const bool pictures = HasDisplay();
  if (!pictures)
  {
    std::cerr << "rapid-anatomy: warning: no X display: the report has no pictures (run "
                 "under xvfb-run for them)"
              << std::endl;
  }
  std::ostringstream table, sections;
  int rows = 0;
  for (const std::string& dir : dirs)
  {
    const std::string path = dir + "/report.json";
    std::ifstream in(path);
    if (!in)
    {
      throw CommandError(path + ": no such file (is " + dir + " a build folder?)");
    }
    const nlohmann::json report = nlohmann::json::parse(in, nullptr, false);
    if (report.is_discarded() || !report.contains("stages"))
    {
      throw CommandError(path + ": not a build report");
    }
    const std::string organ = report.value("organ", std::filesystem::path(dir).filename().string());
    for (const auto& stage : report["stages"])
    {
      table << "<tr><td>" << Escape(organ) << "</td><td>" << Escape(stage.value("name", ""))
            << "</td><td>" << Number(stage.value("seconds", nlohmann::json()), 3) << "</td><td>"
            << Number(stage.value("vertices", nlohmann::json()), 0) << "</td><td>"
            << Number(stage.value("faces", nlohmann::json()), 0) << "</td><td>"
            << Number(stage.value("min_angle", nlohmann::json()), 2) << "</td><td>"
            << Number(stage.value("max_angle", nlohmann::json()), 2) << "</td><td>"
            << Number(stage.value("watertight", nlohmann::json()), 0) << "</td><td>"
            << Number(stage.value("self_intersections", nlohmann::json()), 0) << "</td></tr>\n";
      ++rows;
    }
    sections << "<section><h2>" << Escape(organ) << "</h2><p class='source'>"
             << Escape(report.value("input", "")) << "</p><div class='histograms'>";
    for (const auto& stage : report["stages"])
    {
      if (stage.contains("angle_histogram_10deg"))
      {
        sections << "<figure>" << HistogramSVG(stage["angle_histogram_10deg"]) << "<figcaption>"
                 << Escape(stage.value("name", "")) << "</figcaption></figure>";
      }
    }
    sections << "</div>";
    if (pictures && std::filesystem::exists(dir + "/model.vtp"))
    {
      vtkSmartPointer<vtkPolyData> model = ReadMesh(dir + "/model.vtp");
      sections << "<figure><img alt='" << Escape(organ) << " model' src='"
               << ModelPicture(model, organ) << "'><figcaption>model (bump, texture, jittered "
               << "soft shadows)</figcaption></figure>";
      if (std::filesystem::exists(dir + "/surface_initial.vtp"))
      {
        double largest = 0;
        const std::string map =
          DistancePicture(model, ReadMesh(dir + "/surface_initial.vtp"), largest);
        sections << "<figure><img alt='" << Escape(organ) << " distance map' src='" << map
                 << "'><figcaption>distance to the reconstructed surface (largest "
                 << Number(largest, 2) << " mm)</figcaption></figure>";
      }
    }
    sections << "</section>\n";
  }
  std::ostringstream html;
  html << "<!DOCTYPE html>\n<html lang='en'><head><meta charset='utf-8'><title>RapidAnatomy "
          "report</title><style>body{font-family:sans-serif;margin:2em;color:#222}"
          "table{border-collapse:collapse}td,th{border:1px solid #bbb;padding:3px 8px;"
          "text-align:right}td:first-child,td:nth-child(2){text-align:left}"
          "figure{display:inline-block;margin:0 1em 1em 0}.histograms figure{margin:0 .5em 0 0}"
          "figcaption{font-size:.8em;color:#555}</style></head><body>\n"
       << "<h1>RapidAnatomy report</h1>\n<p class='machine'>Machine: " << Escape(Machine())
       << "</p>\n<table id='stages'><thead><tr><th>organ</th><th>stage</th><th>seconds</th>"
          "<th>vertices</th><th>faces</th><th>min angle °</th><th>max angle °</th>"
          "<th>watertight</th><th>self-intersections</th></tr></thead><tbody>\n"
       << table.str() << "</tbody></table>\n"
       << "<p>Histograms: corner angles in 10° bins, red outside [30°, 120°].</p>\n"
       << preface
       << sections.str()
       // For readers that check the page (a headless browser test): how many images decoded.
       << "<script>window.addEventListener('load',function(){var n=0;"
          "document.querySelectorAll('img').forEach(function(i){if(i.complete&&i.naturalWidth>0)"
          "n++;});document.body.setAttribute('data-images-decoded',n);});</script>\n"
       << "</body></html>\n";
  vtkRAAtomicFile file(output);
  {
    std::ofstream out(file.GetTemporaryPath(), std::ios::binary);
    out << html.str();
    if (!out.good())
    {
      throw CommandError(output + ": cannot write");
    }
  }
  std::string error;
  if (!file.Commit(error))
  {
    throw CommandError(output + ": " + error);
  }
  return { { "report", output }, { "rows", rows }, { "pictures", pictures } };
}

void AddReportCommand(CLI::App& app)
{
  auto* cmd = app.add_subcommand("report",
    "One self-contained HTML page for build outputs: the paper's Table 1 (time, sizes and angle "
    "ranges per stage), angle histograms, distance maps and pictures of the models");
  auto dirs = std::make_shared<std::vector<std::string>>();
  auto output = std::make_shared<std::string>();
  cmd->add_option("dirs", *dirs, "Folders written by `rapid-anatomy build`")->required();
  cmd->add_option("--output,-o", *output, "HTML file to write")->required();
  cmd->callback(
    [dirs, output]()
    {
      const nlohmann::json written = WriteReportPage(*dirs, *output, "");
      std::cout << written.dump(2) << std::endl;
    });
}
}

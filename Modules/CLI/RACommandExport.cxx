// Textured exports for engines and viewers (paper §6.3): glTF binary and OBJ with materials.
#include "RACommand.h"

#include "vtkImageData.h"
#include "vtkPolyData.h"
#include "vtkRAModelExporter.h"
#include "vtkRAOrganTextureSource.h"
#include "vtkRAScenePageWriter.h"
#include "vtkRASurfaceTexturing.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <map>
#include <mutex>
#include <utility>

namespace ra
{
namespace
{
/// A look's colour and normal textures, made once per process: they depend on the look alone
/// (same seed, same bytes), and a scene's organs and exports share them.
std::pair<vtkSmartPointer<vtkImageData>, vtkSmartPointer<vtkImageData>> LookTextures(
  const std::string& look)
{
  static std::mutex mutex;
  static std::map<std::string,
    std::pair<vtkSmartPointer<vtkImageData>, vtkSmartPointer<vtkImageData>>>
    made;
  std::lock_guard<std::mutex> lock(mutex);
  auto& textures = made[look];
  if (!textures.first)
  {
    vtkNew<vtkRAOrganTextureSource> source;
    source->SetOrgan(look.c_str());
    source->Update();
    textures.first = vtkSmartPointer<vtkImageData>::New();
    textures.first->DeepCopy(source->GetColorOutput());
    textures.second = vtkSmartPointer<vtkImageData>::New();
    textures.second->DeepCopy(source->GetNormalOutput());
  }
  return textures;
}
} // namespace

void AddTextureMappingOption(CLI::App& cmd, int& mapping)
{
  static const std::map<std::string, int> mappings = {
    { "charts", vtkRASurfaceTexturing::CHARTS },
    { "orthographic", vtkRASurfaceTexturing::ORTHOGRAPHIC },
  };
  cmd
    .add_option("--texture-mapping",
      mapping,
      "Texture coordinates: charts (each projected along its own direction, no streaks) or "
      "orthographic (the paper's single projection); default charts")
    ->transform(CLI::CheckedTransformer(mappings, CLI::ignore_case));
}

TexturedModel TextureModel(vtkPolyData* model, const std::string& name, int mapping)
{
  const auto t0 = std::chrono::steady_clock::now();
  vtkNew<vtkRASurfaceTexturing> texturing;
  texturing->SetInputData(model);
  texturing->SetMapping(mapping);
  Execute(texturing, "texture coordinates", name);
  TexturedModel textured;
  textured.Mesh = vtkSmartPointer<vtkPolyData>::New();
  textured.Mesh->DeepCopy(texturing->GetOutput());
  textured.Texture = { { "mapping",
                         mapping == vtkRASurfaceTexturing::CHARTS ? "charts" : "orthographic" },
    { "charts", texturing->GetCharts() },
    { "seam_edges", texturing->GetSeamEdges() },
    { "area_stretched_over_2x", texturing->GetAreaStretchedOver2x() },
    { "stretch_p95", texturing->GetStretch95() },
    { "texel_density_ratio", texturing->GetDensityRatio() } };
  textured.Seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return textured;
}

void AddTexturedOrgan(vtkRAModelExporter* exporter,
  const TexturedModel& model,
  const std::string& name,
  int labelValue)
{
  const std::string look = vtkRAOrganTextureSource::GetLookName(name.c_str());
  double color[3];
  vtkRAOrganTextureSource::GetOrganColor(look.c_str(), color);
  const auto [colorTexture, normalTexture] = LookTextures(look);
  exporter->AddOrgan(name.c_str(),
    model.Mesh,
    color,
    colorTexture,
    normalTexture,
    vtkRAOrganTextureSource::GetOrganRoughness(look.c_str()),
    labelValue);
  exporter->SetOrganSurface(exporter->GetNumberOfOrgans() - 1,
    vtkRAOrganTextureSource::GetOrganSpecular(look.c_str()),
    vtkRAOrganTextureSource::GetOrganOpacity(look.c_str()));
}

void WriteScenePage(const std::string& glb, const std::string& html, const std::string& title)
{
  vtkNew<vtkRAScenePageWriter> writer;
  writer->SetSceneFileName(glb.c_str());
  writer->SetFileName(html.c_str());
  writer->SetTitle(title.c_str());
  if (!writer->Write())
  {
    throw CommandError(html + ": cannot write the scene page");
  }
}

nlohmann::json ExportModel(const TexturedModel& model,
  const std::string& name,
  const std::string& dir,
  bool page)
{
  const auto t0 = std::chrono::steady_clock::now();
  vtkNew<vtkRAModelExporter> exporter;
  AddTexturedOrgan(exporter, model, name);
  for (const std::string path : { dir + "/model.glb", dir + "/model.obj" })
  {
    CheckOutputFile(path);
    const bool ok =
      path.back() == 'b' ? exporter->WriteGLB(path.c_str()) : exporter->WriteOBJ(path.c_str());
    if (!ok)
    {
      throw CommandError(path + ": cannot write the textured model");
    }
  }
  nlohmann::json files = { "model.glb", "model.obj", "model.mtl" };
  if (page)
  {
    CheckOutputFile(dir + "/index.html");
    WriteScenePage(dir + "/model.glb", dir + "/index.html", name);
    files.push_back("index.html");
  }
  return { { "name", "export" },
    { "seconds",
      model.Seconds +
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() },
    { "files", files },
    { "texture", model.Texture } };
}
}

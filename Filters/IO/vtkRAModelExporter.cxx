#include "vtkRAModelExporter.h"

#include "vtkRAAtomicFile.h"

#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPNGWriter.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkUnsignedCharArray.h"

#include <tiny_gltf.h>

#include <algorithm>
#include <cctype>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <map>
#include <memory>
#include <mutex>
#include <sstream>
#include <utility>
#include <vector>

vtkStandardNewMacro(vtkRAModelExporter);

namespace
{
/// LPS mm to glTF metres (X left, Y superior, Z anterior).
void ToGLTF(const double lps[3], double scale, float out[3])
{
  out[0] = static_cast<float>(scale * lps[0]);
  out[1] = static_cast<float>(scale * lps[2]);
  out[2] = static_cast<float>(-scale * lps[1]);
}

/// Appends \a bytes to the buffer (4-byte aligned) and returns a buffer view over them.
int AddView(tinygltf::Model& model, const void* bytes, std::size_t size, int target)
{
  std::vector<unsigned char>& data = model.buffers[0].data;
  while (data.size() % 4)
  {
    data.push_back(0);
  }
  tinygltf::BufferView view;
  view.buffer = 0;
  view.byteOffset = data.size();
  view.byteLength = size;
  view.target = target;
  const auto* p = static_cast<const unsigned char*>(bytes);
  data.insert(data.end(), p, p + size);
  model.bufferViews.push_back(view);
  return static_cast<int>(model.bufferViews.size() - 1);
}

int AddAccessor(tinygltf::Model& model,
  int view,
  int componentType,
  int type,
  std::size_t count,
  std::vector<double> min = {},
  std::vector<double> max = {})
{
  tinygltf::Accessor accessor;
  accessor.bufferView = view;
  accessor.componentType = componentType;
  accessor.type = type;
  accessor.count = count;
  accessor.minValues = std::move(min);
  accessor.maxValues = std::move(max);
  model.accessors.push_back(accessor);
  return static_cast<int>(model.accessors.size() - 1);
}

/// An image's PNG bytes, encoded once per image and modification: organs of one look share their
/// textures, and PNG's deflate is most of an export's time. Keyed by the image and its MTime
/// (unique across objects, so a new image at a freed one's address never matches). Encoded
/// under the lock: organs exported side by side share one image, and a writer connects it to
/// its pipeline (writing the image's pipeline information), which two threads must not do at
/// once; each look is encoded once, so the lock costs little.
std::shared_ptr<const std::vector<unsigned char>> EncodePNG(vtkImageData* image)
{
  static std::mutex mutex;
  static std::map<std::pair<const void*, vtkMTimeType>,
    std::shared_ptr<const std::vector<unsigned char>>>
    encoded;
  constexpr std::size_t Kept = 64; // a scene's looks, a few times over
  std::lock_guard<std::mutex> lock(mutex);
  const auto key = std::make_pair(static_cast<const void*>(image), image->GetMTime());
  const auto it = encoded.find(key);
  if (it != encoded.end())
  {
    return it->second;
  }
  vtkNew<vtkPNGWriter> png;
  png->SetInputData(image);
  png->WriteToMemoryOn();
  png->Write();
  vtkUnsignedCharArray* result = png->GetResult();
  auto bytes = std::make_shared<const std::vector<unsigned char>>(
    result->GetPointer(0), result->GetPointer(0) + result->GetNumberOfValues());
  if (encoded.size() >= Kept)
  {
    encoded.clear();
  }
  encoded[key] = bytes;
  return bytes;
}

/// An RGB(A) uchar image as a glTF texture: PNG bytes in a buffer view of the binary chunk, as
/// the glTF specification prefers for .glb (a data URI there draws validator warnings).
int AddTexture(tinygltf::Model& model, vtkImageData* image, const std::string& name)
{
  const auto bytes = EncodePNG(image);
  tinygltf::Image gltfImage;
  gltfImage.name = name;
  gltfImage.mimeType = "image/png";
  gltfImage.bufferView = AddView(model, bytes->data(), bytes->size(), 0);
  model.images.push_back(gltfImage);
  tinygltf::Texture texture;
  texture.source = static_cast<int>(model.images.size() - 1);
  texture.sampler = 0;
  model.textures.push_back(texture);
  return static_cast<int>(model.textures.size() - 1);
}

std::vector<std::array<vtkIdType, 3>> Triangles(vtkPolyData* mesh)
{
  std::vector<std::array<vtkIdType, 3>> triangles;
  vtkIdType n = 0;
  const vtkIdType* ids = nullptr;
  vtkCellArray* polys = mesh->GetPolys();
  for (polys->InitTraversal(); polys->GetNextCell(n, ids);)
  {
    for (vtkIdType k = 1; k + 1 < n; ++k)
    {
      triangles.push_back({ ids[0], ids[k], ids[k + 1] });
    }
  }
  return triangles;
}

/// A material's coat (KHR_materials_clearcoat, declared in the model's extensionsUsed) and
/// blending, where the organ has them.
void SetSurface(tinygltf::Model& model,
  tinygltf::Material& material,
  double clearcoat,
  double opacity)
{
  if (opacity < 1)
  {
    material.alphaMode = "BLEND";
    material.pbrMetallicRoughness.baseColorFactor[3] = opacity;
  }
  if (clearcoat <= 0)
  {
    return;
  }
  const char* const extension = "KHR_materials_clearcoat";
  material.extensions[extension] =
    tinygltf::Value(tinygltf::Value::Object{ { "clearcoatFactor", tinygltf::Value(clearcoat) },
      { "clearcoatRoughnessFactor", tinygltf::Value(vtkRAModelExporter::ClearcoatRoughness) } });
  if (std::find(model.extensionsUsed.begin(), model.extensionsUsed.end(), extension) ==
    model.extensionsUsed.end())
  {
    model.extensionsUsed.push_back(extension);
  }
}
}

void vtkRAModelExporter::AddOrgan(const char* name,
  vtkPolyData* mesh,
  const double color[3],
  vtkImageData* colorTexture,
  vtkImageData* normalTexture,
  double roughness,
  int labelValue)
{
  Organ organ;
  organ.DisplayName = name && *name ? name : "organ";
  // Node, material and file names keep to letters, digits and underscores, which every engine
  // and file system takes; the name as given travels in the node's extras.
  for (char c : organ.DisplayName)
  {
    organ.Name += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  }
  organ.Mesh = mesh;
  std::copy(color, color + 3, organ.Color);
  organ.ColorTexture = colorTexture;
  organ.NormalTexture = normalTexture;
  organ.Roughness = roughness;
  organ.LabelValue = labelValue;
  this->Organs.push_back(organ);
  this->Modified();
}

void vtkRAModelExporter::SetOrganSurface(int index, double clearcoat, double opacity)
{
  if (index < 0 || index >= this->GetNumberOfOrgans())
  {
    vtkErrorMacro(<< "SetOrganSurface: no organ " << index << " (" << this->GetNumberOfOrgans()
                  << " added).");
    return;
  }
  this->Organs[index].Clearcoat = std::min(1.0, std::max(0.0, clearcoat));
  this->Organs[index].Opacity = std::min(1.0, std::max(0.0, opacity));
  this->Modified();
}

void vtkRAModelExporter::RemoveAllOrgans()
{
  this->Organs.clear();
  this->Modified();
}

std::string vtkRAModelExporter::Check() const
{
  if (this->Organs.empty())
  {
    return "no organ to write";
  }
  for (const Organ& organ : this->Organs)
  {
    vtkPointData* pd = organ.Mesh ? organ.Mesh->GetPointData() : nullptr;
    if (!organ.Mesh || organ.Mesh->GetNumberOfPolys() == 0)
    {
      return organ.Name + " has no triangles";
    }
    if (!pd->GetNormals() || !pd->GetTCoords() || !pd->GetTangents())
    {
      return organ.Name + " lacks point normals, texture coordinates or tangents";
    }
    for (vtkImageData* image : { organ.ColorTexture.Get(), organ.NormalTexture.Get() })
    {
      if (image &&
        (!image->GetPointData()->GetScalars() ||
          image->GetPointData()->GetScalars()->GetNumberOfComponents() < 3))
      {
        return organ.Name + " has a texture that is not an RGB image";
      }
    }
  }
  return std::string();
}

bool vtkRAModelExporter::WriteGLB(const char* path)
{
  const std::string problem = this->Check();
  if (!problem.empty())
  {
    vtkErrorMacro(<< path << ": cannot write glTF: " << problem << ".");
    return false;
  }
  tinygltf::Model model;
  model.asset.version = "2.0";
  model.asset.generator = "RapidAnatomy";
  model.buffers.resize(1);
  tinygltf::Sampler sampler;
  sampler.magFilter = TINYGLTF_TEXTURE_FILTER_LINEAR;
  sampler.minFilter = TINYGLTF_TEXTURE_FILTER_LINEAR_MIPMAP_LINEAR;
  sampler.wrapS = TINYGLTF_TEXTURE_WRAP_REPEAT;
  sampler.wrapT = TINYGLTF_TEXTURE_WRAP_REPEAT;
  model.samplers.push_back(sampler);
  tinygltf::Scene scene;
  // Organs of one look share their images: one texture each in the file.
  std::map<vtkImageData*, int> textures;
  auto textureOf = [&](vtkImageData* image, const std::string& name)
  {
    const auto it = textures.find(image);
    return it != textures.end() ? it->second : (textures[image] = AddTexture(model, image, name));
  };
  for (const Organ& organ : this->Organs)
  {
    vtkPolyData* mesh = organ.Mesh;
    vtkPointData* pd = mesh->GetPointData();
    const vtkIdType n = mesh->GetNumberOfPoints();
    std::vector<float> positions(3 * n), normals(3 * n), uvs(2 * n), tangents(4 * n);
    std::vector<double> lo(3, 1e300), hi(3, -1e300);
    for (vtkIdType i = 0; i < n; ++i)
    {
      double p[3], nv[3], t[3];
      mesh->GetPoint(i, p);
      ToGLTF(p, 0.001, &positions[3 * i]);
      pd->GetNormals()->GetTuple(i, nv);
      ToGLTF(nv, 1.0, &normals[3 * i]);
      pd->GetTangents()->GetTuple(i, t);
      ToGLTF(t, 1.0, &tangents[4 * i]);
      tangents[4 * i + 3] = 1.0f;
      // glTF's texture origin is the image's top-left corner.
      uvs[2 * i] = static_cast<float>(pd->GetTCoords()->GetComponent(i, 0));
      uvs[2 * i + 1] = static_cast<float>(1.0 - pd->GetTCoords()->GetComponent(i, 1));
      for (int a = 0; a < 3; ++a)
      {
        lo[a] = std::min(lo[a], static_cast<double>(positions[3 * i + a]));
        hi[a] = std::max(hi[a], static_cast<double>(positions[3 * i + a]));
      }
    }
    std::vector<std::uint32_t> indices;
    for (const auto& t : Triangles(mesh))
    {
      indices.insert(indices.end(),
        { static_cast<std::uint32_t>(t[0]),
          static_cast<std::uint32_t>(t[1]),
          static_cast<std::uint32_t>(t[2]) });
    }
    tinygltf::Primitive primitive;
    primitive.mode = TINYGLTF_MODE_TRIANGLES;
    primitive.indices = AddAccessor(model,
      AddView(model, indices.data(), indices.size() * 4, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER),
      TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT,
      TINYGLTF_TYPE_SCALAR,
      indices.size());
    // Vertex attributes: float arrays, one buffer view each.
    auto attribute = [&](const std::vector<float>& values,
                       int type,
                       std::vector<double> min = {},
                       std::vector<double> max = {})
    {
      return AddAccessor(model,
        AddView(model, values.data(), values.size() * 4, TINYGLTF_TARGET_ARRAY_BUFFER),
        TINYGLTF_COMPONENT_TYPE_FLOAT,
        type,
        n,
        std::move(min),
        std::move(max));
    };
    primitive.attributes["POSITION"] = attribute(positions, TINYGLTF_TYPE_VEC3, lo, hi);
    primitive.attributes["NORMAL"] = attribute(normals, TINYGLTF_TYPE_VEC3);
    primitive.attributes["TEXCOORD_0"] = attribute(uvs, TINYGLTF_TYPE_VEC2);
    primitive.attributes["TANGENT"] = attribute(tangents, TINYGLTF_TYPE_VEC4);

    tinygltf::Material material;
    material.name = organ.Name;
    material.pbrMetallicRoughness.metallicFactor = 0.0;
    material.pbrMetallicRoughness.roughnessFactor = organ.Roughness;
    if (organ.ColorTexture)
    {
      material.pbrMetallicRoughness.baseColorTexture.index =
        textureOf(organ.ColorTexture, organ.Name + "_color");
    }
    else
    {
      material.pbrMetallicRoughness.baseColorFactor = {
        organ.Color[0], organ.Color[1], organ.Color[2], 1.0
      };
    }
    if (organ.NormalTexture)
    {
      material.normalTexture.index = textureOf(organ.NormalTexture, organ.Name + "_normal");
    }
    SetSurface(model, material, organ.Clearcoat, organ.Opacity);
    model.materials.push_back(material);
    primitive.material = static_cast<int>(model.materials.size() - 1);

    tinygltf::Mesh gltfMesh;
    gltfMesh.name = organ.Name;
    gltfMesh.primitives.push_back(primitive);
    model.meshes.push_back(gltfMesh);
    tinygltf::Node node;
    node.name = organ.Name;
    // The base colour travels in the extras too: with a colour texture the material's factor is
    // white, and viewers want the organ's colour for lists and legends.
    tinygltf::Value::Object extras{ { "name", tinygltf::Value(organ.DisplayName) },
      { "color",
        tinygltf::Value(tinygltf::Value::Array{ tinygltf::Value(organ.Color[0]),
          tinygltf::Value(organ.Color[1]),
          tinygltf::Value(organ.Color[2]) }) } };
    if (organ.LabelValue >= 0)
    {
      extras["label"] = tinygltf::Value(organ.LabelValue);
    }
    node.extras = tinygltf::Value(extras);
    node.mesh = static_cast<int>(model.meshes.size() - 1);
    model.nodes.push_back(node);
    scene.nodes.push_back(static_cast<int>(model.nodes.size() - 1));
  }
  model.scenes.push_back(scene);
  model.defaultScene = 0;

  vtkRAAtomicFile file(path);
  tinygltf::TinyGLTF writer;
  if (!writer.WriteGltfSceneToFile(&model, file.GetTemporaryPath(), true, true, false, true))
  {
    vtkErrorMacro(<< path << ": cannot write glTF (tinygltf failed).");
    return false;
  }
  std::string error;
  if (!file.Commit(error))
  {
    vtkErrorMacro(<< path << ": " << error);
    return false;
  }
  return true;
}

bool vtkRAModelExporter::WriteOBJ(const char* path)
{
  const std::string problem = this->Check();
  if (!problem.empty())
  {
    vtkErrorMacro(<< path << ": cannot write OBJ: " << problem << ".");
    return false;
  }
  const std::string objPath = path;
  const std::string stem = objPath.size() > 4 ? objPath.substr(0, objPath.size() - 4) : objPath;
  const std::string folder =
    objPath.find('/') == std::string::npos ? "" : objPath.substr(0, objPath.rfind('/') + 1);
  const std::string mtlPath = stem + ".mtl";
  const std::string mtlName = mtlPath.substr(folder.size());

  // Textures first: the .obj and .mtl name them.
  std::vector<std::unique_ptr<vtkRAAtomicFile>> files;
  auto writePNG = [&](vtkImageData* image, const std::string& name)
  {
    files.emplace_back(new vtkRAAtomicFile(folder + name));
    const auto bytes = EncodePNG(image);
    std::ofstream out(files.back()->GetTemporaryPath(), std::ios::binary);
    out.write(
      reinterpret_cast<const char*>(bytes->data()), static_cast<std::streamsize>(bytes->size()));
    return out.good();
  };
  std::ostringstream mtl, obj;
  mtl << "# RapidAnatomy organ materials\n";
  obj << "# RapidAnatomy organ models, patient LPS millimetres\nmtllib " << mtlName << "\n";
  vtkIdType base = 1;
  for (const Organ& organ : this->Organs)
  {
    mtl << "newmtl " << organ.Name << "\nKd " << organ.Color[0] << " " << organ.Color[1] << " "
        << organ.Color[2] << "\n";
    // OBJ's Phong highlight: the coat's strength, as sharp as the base layer's roughness allows.
    const double ks = organ.Clearcoat > 0 ? organ.Clearcoat : 0.2;
    mtl << "Ks " << ks << " " << ks << " " << ks << "\nNs " << 10 + 90 * (1 - organ.Roughness)
        << "\n";
    if (organ.Opacity < 1)
    {
      mtl << "d " << organ.Opacity << "\n";
    }
    if (organ.ColorTexture)
    {
      const std::string name = organ.Name + "_color.png";
      if (!writePNG(organ.ColorTexture, name))
      {
        vtkErrorMacro(<< folder + name << ": cannot write the texture.");
        return false;
      }
      mtl << "map_Kd " << name << "\n";
    }
    if (organ.NormalTexture)
    {
      const std::string name = organ.Name + "_normal.png";
      if (!writePNG(organ.NormalTexture, name))
      {
        vtkErrorMacro(<< folder + name << ": cannot write the texture.");
        return false;
      }
      mtl << "norm " << name << "\nmap_Bump " << name << "\n";
    }
    vtkPolyData* mesh = organ.Mesh;
    vtkPointData* pd = mesh->GetPointData();
    obj << "o " << organ.Name << "\nusemtl " << organ.Name << "\n" << std::setprecision(9);
    for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
    {
      double p[3];
      mesh->GetPoint(i, p);
      obj << "v " << p[0] << " " << p[1] << " " << p[2] << "\n";
    }
    for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
    {
      obj << "vt " << pd->GetTCoords()->GetComponent(i, 0) << " "
          << pd->GetTCoords()->GetComponent(i, 1) << "\n";
    }
    for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
    {
      double nv[3];
      pd->GetNormals()->GetTuple(i, nv);
      obj << "vn " << nv[0] << " " << nv[1] << " " << nv[2] << "\n";
    }
    for (const auto& t : Triangles(mesh))
    {
      obj << "f";
      for (vtkIdType v : t)
      {
        obj << " " << v + base << "/" << v + base << "/" << v + base;
      }
      obj << "\n";
    }
    base += mesh->GetNumberOfPoints();
  }
  for (const auto& text :
    { std::make_pair(mtlPath, mtl.str()), std::make_pair(objPath, obj.str()) })
  {
    files.emplace_back(new vtkRAAtomicFile(text.first));
    std::ofstream out(files.back()->GetTemporaryPath(), std::ios::binary);
    out << text.second;
    if (!out.good())
    {
      vtkErrorMacro(<< text.first << ": cannot write.");
      return false;
    }
  }
  for (auto& file : files)
  {
    std::string error;
    if (!file->Commit(error))
    {
      vtkErrorMacro(<< file->GetFinalPath() << ": " << error);
      return false;
    }
  }
  return true;
}

void vtkRAModelExporter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Organs: " << this->Organs.size() << "\n";
}

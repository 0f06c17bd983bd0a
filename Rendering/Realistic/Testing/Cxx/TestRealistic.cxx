// Textures, texture coordinates and the textured exports (paper §6.3), without a display.
#include "RAOrganLooks.h"
#include "RATestSupport.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkMath.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkRAModelExporter.h"
#include "vtkRAOrganTextureSource.h"
#include "vtkRASurfaceTexturing.h"
#include "vtkSphereSource.h"

#include <tiny_gltf.h>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>

namespace
{
vtkSmartPointer<vtkImageData> Texture(const char* organ, unsigned int seed, bool normal = false)
{
  vtkNew<vtkRAOrganTextureSource> source;
  source->SetOrgan(organ);
  source->SetSize(128);
  source->SetSeed(seed);
  source->Update();
  auto out = vtkSmartPointer<vtkImageData>::New();
  out->DeepCopy(normal ? source->GetNormalOutput() : source->GetColorOutput());
  return out;
}

double MeanStep(vtkImageData* image, int fromColumn, int toColumn)
{
  int dims[3];
  image->GetDimensions(dims);
  vtkDataArray* v = image->GetPointData()->GetScalars();
  double sum = 0;
  for (int j = 0; j < dims[1]; ++j)
  {
    for (int c = 0; c < 3; ++c)
    {
      sum += std::abs(
        v->GetComponent(fromColumn + dims[0] * j, c) - v->GetComponent(toColumn + dims[0] * j, c));
    }
  }
  return sum / (3 * dims[1]);
}

vtkSmartPointer<vtkPolyData> TexturedSphere()
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetRadius(50);
  sphere->SetThetaResolution(40);
  sphere->SetPhiResolution(30);
  vtkNew<vtkRASurfaceTexturing> texturing;
  texturing->SetInputConnection(sphere->GetOutputPort());
  texturing->SetTileSize(25);
  texturing->Update();
  return texturing->GetOutput();
}
}

TEST(Realistic, TexturesAreSeededAndTile)
{
  auto a = Texture("liver", 7), b = Texture("liver", 7), c = Texture("liver", 8);
  vtkDataArray* va = a->GetPointData()->GetScalars();
  vtkDataArray* vb = b->GetPointData()->GetScalars();
  vtkDataArray* vc = c->GetPointData()->GetScalars();
  bool same = true, differ = false;
  for (vtkIdType i = 0; i < va->GetNumberOfValues(); ++i)
  {
    same = same && va->GetVariantValue(i) == vb->GetVariantValue(i);
    differ = differ || va->GetVariantValue(i) != vc->GetVariantValue(i);
  }
  EXPECT_TRUE(same);
  EXPECT_TRUE(differ);
  // The seam (last column to first) steps no more than neighbouring columns do.
  for (bool normal : { false, true })
  {
    auto t = Texture("liver", 7, normal);
    EXPECT_LT(MeanStep(t, 127, 0), 2.0 * MeanStep(t, 63, 64) + 1.0)
      << (normal ? "normal" : "color");
  }
  // Names pick looks the way users name files and ROIs.
  EXPECT_STREQ(vtkRAOrganTextureSource::GetLookName("ts-liver/model.vtp"), "liver");
  EXPECT_STREQ(vtkRAOrganTextureSource::GetLookName("Gallbladder_planCT"), "gallbladder");
  EXPECT_STREQ(vtkRAOrganTextureSource::GetLookName("Stomach_duo_planCT"), "stomach");
  EXPECT_STREQ(vtkRAOrganTextureSource::GetLookName("kidney_left"), "kidney");
  EXPECT_STREQ(vtkRAOrganTextureSource::GetLookName("Hepatic vein"), "vein");
  EXPECT_STREQ(vtkRAOrganTextureSource::GetLookName("urinary_bladder"), "bladder");
  EXPECT_STREQ(vtkRAOrganTextureSource::GetLookName("aorta"), "artery");
  EXPECT_STREQ(vtkRAOrganTextureSource::GetLookName("vertebrae_L1"), "bone");
  EXPECT_STREQ(vtkRAOrganTextureSource::GetLookName("Areola"), "generic");
  EXPECT_STREQ(vtkRAOrganTextureSource::GetLookName(nullptr), "generic");
  // Liver and gallbladder look different.
  double liver[3], gallbladder[3];
  vtkRAOrganTextureSource::GetOrganColor("liver", liver);
  vtkRAOrganTextureSource::GetOrganColor("gallbladder", gallbladder);
  EXPECT_GT(liver[0], liver[1]);
  EXPECT_GT(gallbladder[1], gallbladder[0]);
}

TEST(Realistic, EveryLookHasAFinishOfItsOwn)
{
  // Wet, glossy viscera shine: the liver's highlight is stronger and sharper than bone's.
  const ra::OrganLook& liver = ra::FindOrganLook("liver");
  const ra::OrganLook& bone = ra::FindOrganLook("vertebrae_L1");
  EXPECT_GT(liver.Specular, bone.Specular);
  EXPECT_GT(ra::SpecularPowerOf(liver), ra::SpecularPowerOf(bone));
  EXPECT_LT(liver.Roughness, bone.Roughness);
  // The gallbladder is translucent, the liver opaque.
  EXPECT_LT(vtkRAOrganTextureSource::GetOrganOpacity("gallbladder"), 1.0);
  EXPECT_GT(vtkRAOrganTextureSource::GetOrganOpacity("gallbladder"), 0.3);
  EXPECT_EQ(vtkRAOrganTextureSource::GetOrganOpacity("liver"), 1.0);
  // Every value in its range, and the table's looks told apart by their finish too.
  std::set<std::string> names;
  for (const char* organ : { "gallbladder",
         "aorta",
         "vena cava",
         "liver",
         "kidney",
         "spleen",
         "pancreas",
         "stomach",
         "colon",
         "urinary_bladder",
         "adrenal",
         "rib",
         "iliopsoas",
         "lung",
         "heart",
         "fat",
         "Areola" })
  {
    const ra::OrganLook& look = ra::FindOrganLook(organ);
    names.insert(look.Name);
    EXPECT_GT(look.Roughness, 0.0) << organ;
    EXPECT_LE(look.Roughness, 1.0) << organ;
    EXPECT_GE(look.Specular, 0.0) << organ;
    EXPECT_LE(look.Specular, 1.0) << organ;
    EXPECT_GE(look.NormalStrength, 0.0) << organ;
    EXPECT_GT(look.Opacity, 0.0) << organ;
    EXPECT_LE(look.Opacity, 1.0) << organ;
    const double power = ra::SpecularPowerOf(look);
    EXPECT_GE(power, 4.0) << organ;
    EXPECT_LE(power, 256.0) << organ;
  }
  EXPECT_EQ(names.size(), 17u);
  // The normal map's relief follows the look's strength: the liver's is gentler than muscle's.
  auto relief = [](const char* organ)
  {
    vtkNew<vtkRAOrganTextureSource> source;
    source->SetOrgan(organ);
    source->SetSize(128);
    source->Update();
    vtkDataArray* normals = source->GetNormalOutput()->GetPointData()->GetScalars();
    double tilt = 0;
    for (vtkIdType i = 0; i < normals->GetNumberOfTuples(); ++i)
    {
      tilt += 1.0 - (normals->GetComponent(i, 2) / 127.5 - 1.0);
    }
    return tilt / normals->GetNumberOfTuples();
  };
  EXPECT_LT(relief("liver"), 0.7 * relief("muscle"));
}

TEST(Realistic, SurfaceTexturingGivesNormalsCoordinatesTangents)
{
  auto mesh = TexturedSphere();
  vtkPointData* pd = mesh->GetPointData();
  ASSERT_NE(pd->GetNormals(), nullptr);
  ASSERT_NE(pd->GetTCoords(), nullptr);
  ASSERT_NE(pd->GetTangents(), nullptr);
  double range[2];
  pd->GetTCoords()->GetRange(range, 0);
  EXPECT_GT(range[1] - range[0], 2.5); // a chart spans over 60 mm, repeating every 25 mm
  double worst = 0;
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    double n[3], t[3];
    pd->GetNormals()->GetTuple(i, n);
    pd->GetTangents()->GetTuple(i, t);
    if (vtkMath::Norm(t) > 0.5)
    {
      worst = std::max(worst, std::abs(vtkMath::Dot(n, t)) / vtkMath::Norm(t));
    }
  }
  EXPECT_LT(worst, 0.05);

  vtkNew<vtkRASurfaceTexturing> empty;
  vtkNew<ratest::MessageLog> log;
  log->Watch(empty);
  empty->SetInputData(vtkNew<vtkPolyData>());
  empty->Update();
  EXPECT_FALSE(log->Errors.empty());
}

TEST(Realistic, ChartsKeepTheTextureUnstretched)
{
  // A sphere turns every way: the paper's single projection streaks its sides, charts do not.
  vtkNew<vtkSphereSource> sphere;
  sphere->SetRadius(50);
  sphere->SetThetaResolution(60);
  sphere->SetPhiResolution(40);
  for (int mapping : { vtkRASurfaceTexturing::CHARTS, vtkRASurfaceTexturing::ORTHOGRAPHIC })
  {
    vtkNew<vtkRASurfaceTexturing> texturing;
    texturing->SetInputConnection(sphere->GetOutputPort());
    texturing->SetMapping(mapping);
    texturing->Update();
    if (mapping == vtkRASurfaceTexturing::ORTHOGRAPHIC)
    {
      EXPECT_GT(texturing->GetAreaStretchedOver2x(), 0.2);
      EXPECT_GT(texturing->GetDensityRatio(), 2.0);
      continue;
    }
    EXPECT_LE(texturing->GetAreaStretchedOver2x(), 0.0);
    EXPECT_LT(texturing->GetStretch95(), 2.0);
    EXPECT_LT(texturing->GetDensityRatio(), 2.0);
    EXPECT_EQ(texturing->GetCharts(), 6); // one per axis direction on a sphere
    // Every chart repeats the texture every TileSize mm across its tilt: the larger singular
    // value of the surface-to-texture map is 1 / TileSize on every triangle.
    const double scale = 1.0 / texturing->GetTileSize();
    vtkPolyData* mesh = texturing->GetOutput();
    EXPECT_EQ(mesh->GetNumberOfPolys(), sphere->GetOutput()->GetNumberOfPolys());
    EXPECT_GT(mesh->GetNumberOfPoints(), sphere->GetOutput()->GetNumberOfPoints()); // seams split
    // Tangent frames agree with the coordinates: t along +u, n x t along +v, on every triangle.
    vtkPointData* pd = mesh->GetPointData();
    int disagree = 0;
    double shortest = 1e300;
    for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
    {
      vtkIdType npts;
      const vtkIdType* ids;
      mesh->GetCellPoints(c, npts, ids);
      double p[3][3], uv[3][2], n[3], t[3], b[3], e1[3], e2[3];
      for (int k = 0; k < 3; ++k)
      {
        mesh->GetPoint(ids[k], p[k]);
        pd->GetTCoords()->GetTuple(ids[k], uv[k]);
      }
      pd->GetNormals()->GetTuple(ids[0], n);
      pd->GetTangents()->GetTuple(ids[0], t);
      vtkMath::Cross(n, t, b);
      vtkMath::Subtract(p[1], p[0], e1);
      vtkMath::Subtract(p[2], p[0], e2);
      // The 3D directions of +u and +v over the triangle (dp = e1 * a + e2 * b for du, dv).
      const double du1 = uv[1][0] - uv[0][0], dv1 = uv[1][1] - uv[0][1];
      const double du2 = uv[2][0] - uv[0][0], dv2 = uv[2][1] - uv[0][1];
      const double det = du1 * dv2 - du2 * dv1;
      double alongU[3], alongV[3];
      for (int a = 0; a < 3; ++a)
      {
        alongU[a] = (dv2 * e1[a] - dv1 * e2[a]) / det;
        alongV[a] = (-du2 * e1[a] + du1 * e2[a]) / det;
      }
      disagree += vtkMath::Dot(t, alongU) <= 0 || vtkMath::Dot(b, alongV) <= 0;
      // One unit of u or v spans at least TileSize mm, exactly so along the chart's plane.
      shortest = std::min({ shortest, vtkMath::Norm(alongU), vtkMath::Norm(alongV) });
    }
    EXPECT_EQ(disagree, 0);
    EXPECT_NEAR(shortest * scale, 1.0, 0.02);
  }
}

TEST(Realistic, GLBLoadsBackWithEveryAttribute)
{
  const std::string dir = ratest::ScratchDir("RealisticGLB");
  auto mesh = TexturedSphere();
  vtkNew<vtkRAModelExporter> exporter;
  double color[3];
  vtkRAOrganTextureSource::GetOrganColor("liver", color);
  exporter->AddOrgan("liver", mesh, color, Texture("liver", 1), Texture("liver", 1, true));
  exporter->AddOrgan("gallbladder", mesh, color); // colour only
  exporter->SetOrganSurface(0, 0.55, 1.0);        // a wet coat
  exporter->SetOrganSurface(1, 0.0, 0.7);         // translucent, no coat
  {
    vtkNew<ratest::MessageLog> log;
    exporter->AddObserver(vtkCommand::ErrorEvent, log);
    exporter->SetOrganSurface(2, 0.5, 1.0);
    EXPECT_NE(log->AllErrors().find("no organ 2"), std::string::npos);
    exporter->RemoveObserver(log);
  }
  ASSERT_TRUE(exporter->WriteGLB((dir + "/scene.glb").c_str()));
  ASSERT_TRUE(exporter->WriteOBJ((dir + "/scene.obj").c_str()));
  for (const char* f : { "scene.obj", "scene.mtl", "liver_color.png", "liver_normal.png" })
  {
    EXPECT_TRUE(std::filesystem::exists(dir + "/" + f)) << f;
  }

  tinygltf::Model model;
  tinygltf::TinyGLTF loader;
  std::string error, warning;
  ASSERT_TRUE(loader.LoadBinaryFromFile(&model, &error, &warning, dir + "/scene.glb")) << error;
  ASSERT_EQ(model.nodes.size(), 2u);
  EXPECT_EQ(model.nodes[0].name, "liver");
  EXPECT_EQ(model.nodes[1].name, "gallbladder");
  const tinygltf::Primitive& primitive = model.meshes[model.nodes[0].mesh].primitives[0];
  for (const char* attribute : { "POSITION", "NORMAL", "TEXCOORD_0", "TANGENT" })
  {
    ASSERT_TRUE(primitive.attributes.count(attribute)) << attribute;
    EXPECT_EQ(model.accessors[primitive.attributes.at(attribute)].count,
      static_cast<std::size_t>(mesh->GetNumberOfPoints()))
      << attribute;
  }
  EXPECT_EQ(model.accessors[primitive.indices].count, 3u * mesh->GetNumberOfPolys());
  // Metres, superior up: a 50 mm sphere spans 0.1 m on every axis.
  const tinygltf::Accessor& position = model.accessors[primitive.attributes.at("POSITION")];
  EXPECT_NEAR(position.maxValues[1] - position.minValues[1], 0.1, 1e-3);
  const tinygltf::Material& material = model.materials[primitive.material];
  ASSERT_GE(material.pbrMetallicRoughness.baseColorTexture.index, 0);
  ASSERT_GE(material.normalTexture.index, 0);
  const tinygltf::Image& image = model.images[model.textures[material.normalTexture.index].source];
  EXPECT_EQ(image.width, 128);
  EXPECT_EQ(image.height, 128);
  const tinygltf::Material& plain =
    model.materials[model.meshes[model.nodes[1].mesh].primitives[0].material];
  EXPECT_LT(plain.pbrMetallicRoughness.baseColorTexture.index, 0);
  EXPECT_NEAR(plain.pbrMetallicRoughness.baseColorFactor[0], color[0], 1e-9);
  // The surfaces: the liver coated and opaque, the gallbladder blended at its opacity.
  EXPECT_EQ(material.alphaMode, "OPAQUE");
  ASSERT_TRUE(material.extensions.count("KHR_materials_clearcoat"));
  EXPECT_NEAR(
    material.extensions.at("KHR_materials_clearcoat").Get("clearcoatFactor").GetNumberAsDouble(),
    0.55,
    1e-9);
  EXPECT_EQ(model.extensionsUsed, std::vector<std::string>{ "KHR_materials_clearcoat" });
  EXPECT_EQ(plain.alphaMode, "BLEND");
  EXPECT_NEAR(plain.pbrMetallicRoughness.baseColorFactor[3], 0.7, 1e-9);
  EXPECT_FALSE(plain.extensions.count("KHR_materials_clearcoat"));
  std::ifstream mtl(dir + "/scene.mtl");
  const std::string mtlText(
    (std::istreambuf_iterator<char>(mtl)), std::istreambuf_iterator<char>());
  EXPECT_NE(mtlText.find("Ks 0.55 0.55 0.55"), std::string::npos) << mtlText;
  EXPECT_NE(mtlText.find("d 0.7\n"), std::string::npos) << mtlText;

  // A mesh without texture coordinates is refused, and nothing is written.
  vtkNew<vtkSphereSource> bare;
  bare->Update();
  vtkNew<vtkRAModelExporter> bad;
  vtkNew<ratest::MessageLog> log;
  bad->AddObserver(vtkCommand::ErrorEvent, log);
  bad->AddOrgan("bare", bare->GetOutput(), color);
  EXPECT_FALSE(bad->WriteGLB((dir + "/bad.glb").c_str()));
  EXPECT_FALSE(std::filesystem::exists(dir + "/bad.glb"));
  EXPECT_NE(log->AllErrors().find("texture coordinates"), std::string::npos);
}

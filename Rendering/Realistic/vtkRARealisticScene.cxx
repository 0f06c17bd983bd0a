#include "vtkRARealisticScene.h"

#include "RAOrganLooks.h"
#include "vtkRAOrganTextureSource.h"
#include "vtkRAShadowMapPass.h"
#include "vtkRASurfaceTexturing.h"

#include "vtkActor.h"
#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkCameraPass.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkLight.h"
#include "vtkMath.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderPassCollection.h"
#include "vtkRenderer.h"
#include "vtkSequencePass.h"
#include "vtkShaderProperty.h"
#include "vtkShadowMapBakerPass.h"
#include "vtkTexture.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkRARealisticScene);

namespace
{
constexpr double Ambient = 0.15, Diffuse = 0.85;

/// The line of VTK 9.1's fragment shader that writes the per-pixel lighting.
const char* const PerPixelLightingResult =
  "gl_FragData[0] = vec4(ambientColor + diffuse + specular, opacity);";

/// Gouraud's replacement: the lighting interpolated from the vertices, its direct (diffuse and
/// specular) share darkened by the shadow factor that vtkRAShadowMapPass defines, if it runs.
std::string GouraudLightingResult(double opacity)
{
  std::ostringstream code;
  code << "float raLit = 1.0;\n"
       << "#ifdef RA_SHADOW_FACTOR\n"
       << "  raLit = RA_SHADOW_FACTOR;\n"
       << "#endif\n"
       << "  gl_FragData[0] = vec4(vertexColorVSOutput.rgb * (1.0 - "
       << Diffuse / (Ambient + Diffuse) << " * (1.0 - raLit)), " << opacity << ");";
  return code.str();
}

/// The per-pixel result of a translucent organ. VTK is told the organ is opaque, so that it is
/// drawn in the opaque pass, casts and receives shadows and writes depth; the organ blends over
/// what was drawn before it (Internals::DrawTranslucentLast).
std::string TranslucentLightingResult(double opacity)
{
  std::ostringstream code;
  code << "gl_FragData[0] = vec4(ambientColor + diffuse + specular, " << opacity << ");";
  return code.str();
}

vtkSmartPointer<vtkTexture> MakeTexture(vtkImageData* image, bool color, double anisotropy)
{
  auto copy = vtkSmartPointer<vtkImageData>::New();
  copy->DeepCopy(image);
  auto texture = vtkSmartPointer<vtkTexture>::New();
  texture->SetInputData(copy);
  texture->RepeatOn();
  texture->InterpolateOn();
  texture->MipmapOn();
  texture->SetMaximumAnisotropicFiltering(static_cast<float>(anisotropy));
  texture->SetUseSRGBColorSpace(color);
  return texture;
}
}

struct vtkRARealisticScene::Internals
{
  struct Organ
  {
    vtkSmartPointer<vtkPolyData> Mesh;
    vtkNew<vtkPolyDataMapper> Mapper;
    vtkNew<vtkActor> Actor;
    vtkSmartPointer<vtkTexture> Color, Normal;
    vtkNew<vtkUnsignedCharArray> VertexColors;
    double BaseColor[3];
    double Specular, SpecularPower, Opacity;
  };
  std::vector<std::unique_ptr<Organ>> Organs;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkLight> Light;
  vtkNew<vtkCallbackCommand> BeforeRender;
  int Shading = Phong;
  int Shadows = NoShadows;
  double Anisotropy = 1;
  vtkNew<vtkRAShadowMapPass> ShadowPass;
  vtkNew<vtkCameraPass> CameraPass;
  double Radius = 1;

  /// The light's cone just covers the organs' bounding sphere from where the light is.
  void AimLight()
  {
    double p[3];
    this->Light->GetPosition(p);
    const double d = std::sqrt(vtkMath::Distance2BetweenPoints(p, this->Centre));
    this->Light->SetFocalPoint(this->Centre);
    const double half =
      d > this->Radius ? vtkMath::DegreesFromRadians(std::asin(this->Radius / d)) : 80.0;
    this->Light->SetConeAngle(std::min(80.0, half * 1.15));
  }
  bool Texturing = true;
  int TextureMapping = vtkRASurfaceTexturing::CHARTS;
  double Centre[3] = { 0, 0, 0 };

  void Apply()
  {
    for (auto& organ : this->Organs)
    {
      vtkProperty* property = organ->Actor->GetProperty();
      // A texture carries the colour itself (VTK multiplies it by the material's).
      if (this->Texturing)
      {
        property->SetColor(1, 1, 1);
      }
      else
      {
        property->SetColor(organ->BaseColor);
      }
      property->SetAmbient(Ambient);
      property->SetDiffuse(Diffuse);
      property->SetSpecular(organ->Specular);
      property->SetSpecularPower(organ->SpecularPower);
      // A translucent organ shows its front wall only (its own back faces would blend in the
      // order they happen to be drawn).
      property->SetBackfaceCulling(organ->Opacity < 1);
      property->RemoveTexture("normalTex");
      organ->Actor->SetTexture(this->Texturing ? organ->Color.Get() : nullptr);
      vtkShaderProperty* shader = organ->Actor->GetShaderProperty();
      shader->ClearFragmentShaderReplacement(PerPixelLightingResult, false);
      if (this->Shading == Gouraud)
      {
        // Lit at the vertices (BakeGouraud): the colours interpolate across faces and replace the
        // per-pixel result. The lighting stays on so that the fragment shader has the positions
        // and normals a shadow lookup needs; the shadow, if any, scales the direct part.
        property->LightingOn();
        organ->Mapper->ScalarVisibilityOn();
        organ->Mapper->SetColorModeToDirectScalars();
        organ->Mapper->SetScalarModeToUsePointFieldData();
        organ->Mapper->SelectColorArray("GouraudLighting");
        shader->AddFragmentShaderReplacement(
          PerPixelLightingResult, false, GouraudLightingResult(organ->Opacity), false);
      }
      else
      {
        property->LightingOn();
        property->SetInterpolationToPhong();
        organ->Mapper->ScalarVisibilityOff();
        if (organ->Opacity < 1)
        {
          shader->AddFragmentShaderReplacement(
            PerPixelLightingResult, false, TranslucentLightingResult(organ->Opacity), false);
        }
        if (this->Shading == Bump)
        {
          property->SetNormalTexture(organ->Normal);
        }
      }
    }
  }

  /// Translucent organs go to the end of the renderer's list, so that what lies behind them is
  /// drawn first and shows through.
  void DrawTranslucentLast()
  {
    for (auto& organ : this->Organs)
    {
      if (organ->Opacity < 1)
      {
        this->Renderer->RemoveActor(organ->Actor);
        this->Renderer->AddActor(organ->Actor);
      }
    }
  }

  /// Per-vertex lighting for the Gouraud mode, for the current camera and light.
  void BakeGouraud()
  {
    if (this->Shading != Gouraud)
    {
      return;
    }
    double light[3], camera[3], lightColor[3];
    this->Light->GetTransformedPosition(light);
    this->Renderer->GetActiveCamera()->GetPosition(camera);
    this->Light->GetDiffuseColor(lightColor);
    const double intensity = this->Light->GetIntensity();
    for (auto& organ : this->Organs)
    {
      vtkPolyData* mesh = organ->Mesh;
      vtkDataArray* normals = mesh->GetPointData()->GetNormals();
      vtkUnsignedCharArray* colors = organ->VertexColors;
      const vtkIdType n = mesh->GetNumberOfPoints();
      colors->SetNumberOfComponents(3);
      colors->SetNumberOfTuples(n);
      // With a texture the lighting modulates it; without, it shades the organ's colour.
      const double base[3] = { this->Texturing ? 1.0 : organ->BaseColor[0],
        this->Texturing ? 1.0 : organ->BaseColor[1],
        this->Texturing ? 1.0 : organ->BaseColor[2] };
      for (vtkIdType i = 0; i < n; ++i)
      {
        double p[3], nv[3], l[3], v[3], h[3];
        mesh->GetPoint(i, p);
        normals->GetTuple(i, nv);
        for (int a = 0; a < 3; ++a)
        {
          l[a] = light[a] - p[a];
          v[a] = camera[a] - p[a];
        }
        vtkMath::Normalize(l);
        vtkMath::Normalize(v);
        for (int a = 0; a < 3; ++a)
        {
          h[a] = l[a] + v[a];
        }
        vtkMath::Normalize(h);
        const double diffuse = std::max(0.0, vtkMath::Dot(nv, l));
        const double specular =
          diffuse > 0 ? std::pow(std::max(0.0, vtkMath::Dot(nv, h)), organ->SpecularPower) : 0.0;
        for (int c = 0; c < 3; ++c)
        {
          const double value = base[c] * (Ambient + Diffuse * diffuse * intensity * lightColor[c]) +
            organ->Specular * specular * intensity * lightColor[c];
          colors->SetTypedComponent(
            i, c, static_cast<unsigned char>(std::lround(255 * std::min(1.0, value))));
        }
      }
      colors->Modified();
    }
  }

  static void OnRender(vtkObject*, unsigned long, void* clientData, void*)
  {
    static_cast<Internals*>(clientData)->BakeGouraud();
  }
};

vtkRARealisticScene::vtkRARealisticScene()
  : Impl(new Internals)
{
  Internals& d = *this->Impl;
  d.Light->SetLightTypeToSceneLight();
  d.Light->SetPositional(true);
  d.Light->SetConeAngle(60);
  d.Light->SetExponent(0);
  // Shadowed surfaces keep a little of the light (skin and tissue scatter): not pitch black.
  d.Light->SetShadowAttenuation(0.85);
  {
    vtkNew<vtkSequencePass> sequence;
    vtkNew<vtkRenderPassCollection> passes;
    passes->AddItem(d.ShadowPass->GetShadowMapBakerPass());
    passes->AddItem(d.ShadowPass);
    sequence->SetPasses(passes);
    d.CameraPass->SetDelegatePass(sequence);
  }
  d.Light->SetAttenuationValues(1, 0, 0);
  d.Renderer->AddLight(d.Light);
  d.Renderer->SetAutomaticLightCreation(false);
  d.Renderer->SetBackground(0.08, 0.09, 0.11);
  d.Renderer->SetBackground2(0.28, 0.30, 0.34);
  d.Renderer->GradientBackgroundOn();
  d.BeforeRender->SetCallback(&Internals::OnRender);
  d.BeforeRender->SetClientData(&d);
  d.Renderer->AddObserver(vtkCommand::StartEvent, d.BeforeRender);
}

vtkRARealisticScene::~vtkRARealisticScene() = default;

void vtkRARealisticScene::AddOrgan(vtkPolyData* mesh, const char* organ)
{
  Internals& d = *this->Impl;
  auto o = std::make_unique<Internals::Organ>();
  vtkNew<vtkRASurfaceTexturing> texturing;
  texturing->SetInputData(mesh);
  texturing->SetMapping(d.TextureMapping);
  texturing->Update();
  o->Mesh = vtkSmartPointer<vtkPolyData>::New();
  o->Mesh->DeepCopy(texturing->GetOutput());
  if (o->Mesh->GetNumberOfPolys() == 0)
  {
    vtkErrorMacro("The " << (organ ? organ : "organ") << " mesh has no triangles.");
    return;
  }
  o->VertexColors->SetName("GouraudLighting");
  o->Mesh->GetPointData()->AddArray(o->VertexColors);
  vtkNew<vtkRAOrganTextureSource> textures;
  textures->SetOrgan(organ ? organ : "generic");
  textures->Update();
  // The texture holds display colours, like the material colour: no sRGB decoding.
  o->Color = MakeTexture(textures->GetColorOutput(), false, d.Anisotropy);
  o->Normal = MakeTexture(textures->GetNormalOutput(), false, d.Anisotropy);
  const ra::OrganLook& look = ra::FindOrganLook(organ ? organ : "");
  std::copy(look.Color, look.Color + 3, o->BaseColor);
  o->Specular = look.Specular;
  o->SpecularPower = ra::SpecularPowerOf(look);
  o->Opacity = look.Opacity;
  o->Mapper->SetInputData(o->Mesh);
  o->Actor->SetMapper(o->Mapper);
  d.Renderer->AddActor(o->Actor);
  d.Organs.push_back(std::move(o));
  d.DrawTranslucentLast();
  d.Apply();
  this->Modified();
}

void vtkRARealisticScene::SetShading(int shading)
{
  this->Impl->Shading = std::max(0, std::min(2, shading));
  this->Impl->Apply();
  this->Modified();
}

int vtkRARealisticScene::GetShading() const
{
  return this->Impl->Shading;
}

void vtkRARealisticScene::SetTexturing(bool on)
{
  this->Impl->Texturing = on;
  this->Impl->Apply();
  this->Modified();
}

bool vtkRARealisticScene::GetTexturing() const
{
  return this->Impl->Texturing;
}

void vtkRARealisticScene::SetTextureMapping(int mapping)
{
  this->Impl->TextureMapping = mapping == vtkRASurfaceTexturing::ORTHOGRAPHIC
    ? vtkRASurfaceTexturing::ORTHOGRAPHIC
    : vtkRASurfaceTexturing::CHARTS;
  this->Modified();
}

int vtkRARealisticScene::GetTextureMapping() const
{
  return this->Impl->TextureMapping;
}

void vtkRARealisticScene::SetShadows(int filter)
{
  Internals& d = *this->Impl;
  d.Shadows = std::max(-1, std::min(2, filter));
  if (d.Shadows == NoShadows)
  {
    d.Renderer->SetPass(nullptr);
  }
  else
  {
    d.ShadowPass->SetFilter(d.Shadows);
    d.Renderer->SetPass(d.CameraPass);
  }
  this->Modified();
}

void vtkRARealisticScene::SetTextureAnisotropy(double anisotropy)
{
  Internals& d = *this->Impl;
  d.Anisotropy = std::max(1.0, anisotropy);
  for (auto& organ : d.Organs)
  {
    organ->Color->SetMaximumAnisotropicFiltering(static_cast<float>(d.Anisotropy));
    organ->Normal->SetMaximumAnisotropicFiltering(static_cast<float>(d.Anisotropy));
  }
  this->Modified();
}

double vtkRARealisticScene::GetTextureAnisotropy() const
{
  return this->Impl->Anisotropy;
}

int vtkRARealisticScene::GetShadows() const
{
  return this->Impl->Shadows;
}

vtkRAShadowMapPass* vtkRARealisticScene::GetShadowPass() const
{
  return this->Impl->ShadowPass;
}

void vtkRARealisticScene::SetLightIntensity(double intensity)
{
  this->Impl->Light->SetIntensity(intensity);
}

void vtkRARealisticScene::SetLightColor(double r, double g, double b)
{
  this->Impl->Light->SetColor(r, g, b);
}

vtkRenderer* vtkRARealisticScene::GetRenderer() const
{
  return this->Impl->Renderer;
}

vtkLight* vtkRARealisticScene::GetLight() const
{
  return this->Impl->Light;
}

void vtkRARealisticScene::ResetView()
{
  Internals& d = *this->Impl;
  double bounds[6];
  d.Renderer->ComputeVisiblePropBounds(bounds);
  if (!vtkMath::AreBoundsInitialized(bounds))
  {
    return;
  }
  for (int a = 0; a < 3; ++a)
  {
    d.Centre[a] = 0.5 * (bounds[2 * a] + bounds[2 * a + 1]);
  }
  const double size =
    std::max({ bounds[1] - bounds[0], bounds[3] - bounds[2], bounds[5] - bounds[4] });
  // The patient faces the viewer (anterior, -y in LPS, toward the camera), head up (+z).
  vtkCamera* camera = d.Renderer->GetActiveCamera();
  camera->SetFocalPoint(d.Centre);
  camera->SetPosition(d.Centre[0], d.Centre[1] - 3 * size, d.Centre[2]);
  camera->SetViewUp(0, 0, 1);
  d.Renderer->ResetCamera();
  d.Radius = 0.5 *
    std::sqrt((bounds[1] - bounds[0]) * (bounds[1] - bounds[0]) +
      (bounds[3] - bounds[2]) * (bounds[3] - bounds[2]) +
      (bounds[5] - bounds[4]) * (bounds[5] - bounds[4]));
  // Above the viewer and to the left, 52 degrees up and 58 degrees off the line of sight, as an
  // operating light stands: the organs' front is lit, and their shadows fall down and sideways
  // onto the organs below them, where the viewer sees them (a light beside the eye hides each
  // shadow behind the organ that casts it).
  d.Light->SetPosition(
    d.Centre[0] - 1.0 * size, d.Centre[1] - 1.6 * size, d.Centre[2] + 2.4 * size);
  d.AimLight();
}

void vtkRARealisticScene::SetLightPosition(double x, double y, double z)
{
  this->Impl->Light->SetPosition(x, y, z);
  this->Impl->AimLight();
  this->Modified();
}

void vtkRARealisticScene::MoveLight(double azimuth, double elevation, double distanceFactor)
{
  Internals& d = *this->Impl;
  double p[3];
  d.Light->GetPosition(p);
  double r[3] = { p[0] - d.Centre[0], p[1] - d.Centre[1], p[2] - d.Centre[2] };
  // Azimuth about the patient's long axis (z), elevation toward it.
  const double a = vtkMath::RadiansFromDegrees(azimuth);
  const double x = r[0] * std::cos(a) - r[1] * std::sin(a);
  const double y = r[0] * std::sin(a) + r[1] * std::cos(a);
  r[0] = x;
  r[1] = y;
  const double horizontal = std::hypot(r[0], r[1]);
  const double length = vtkMath::Norm(r);
  double e = std::atan2(r[2], horizontal) + vtkMath::RadiansFromDegrees(elevation);
  e = std::max(-1.5, std::min(1.5, e));
  const double scale = horizontal > 0 ? length * std::cos(e) / horizontal : 0;
  r[0] *= scale;
  r[1] *= scale;
  r[2] = length * std::sin(e);
  for (int c = 0; c < 3; ++c)
  {
    r[c] *= distanceFactor;
  }
  d.Light->SetPosition(d.Centre[0] + r[0], d.Centre[1] + r[1], d.Centre[2] + r[2]);
  d.AimLight();
  this->Modified();
}

void vtkRARealisticScene::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Organs: " << this->Impl->Organs.size() << "\n";
  os << indent << "Shading: " << this->Impl->Shading << "\n";
  os << indent << "Texturing: " << this->Impl->Texturing << "\n";
}

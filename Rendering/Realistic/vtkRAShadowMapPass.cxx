#include "vtkRAShadowMapPass.h"
#include "vtkRAShadowMapBakerPass.h"

#include "vtkCamera.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkShaderProgram.h"
#include "vtkShadowMapBakerPass.h"

#include <cmath>
#include <sstream>

vtkStandardNewMacro(vtkRAShadowMapPass);

namespace
{
// The percentage-closer lookup. The baker stores exp(depthC * depth) (for VTK's exponential
// filter); each tap takes the logarithm back to a depth and compares.
const char* const PCFLookup = R"glsl(
uniform int raShadowFilter;
uniform int raShadowBoxSize;
uniform int raShadowTaps;
uniform float raShadowRadius;
uniform float raShadowBias;
uniform float raShadowTexel;
uniform float raShadowNormalOffset;
const vec2 raPoisson[32] = vec2[](
  vec2(-0.613, 0.617), vec2(0.170, -0.040), vec2(-0.299, 0.791), vec2(0.645, 0.493),
  vec2(-0.651, 0.718), vec2(0.421, 0.027), vec2(-0.817, -0.271), vec2(-0.705, -0.668),
  vec2(0.977, -0.108), vec2(0.063, -0.536), vec2(0.142, 0.290), vec2(-0.080, -0.995),
  vec2(-0.414, -0.134), vec2(0.356, -0.890), vec2(-0.243, 0.353), vec2(0.820, -0.555),
  vec2(-0.970, 0.090), vec2(0.551, 0.823), vec2(-0.140, -0.402), vec2(0.252, 0.606),
  vec2(-0.420, -0.852), vec2(0.710, -0.250), vec2(0.070, 0.950), vec2(-0.530, 0.300),
  vec2(0.960, 0.250), vec2(-0.250, -0.700), vec2(0.470, -0.520), vec2(-0.870, 0.470),
  vec2(0.300, 0.300), vec2(-0.050, 0.560), vec2(0.600, 0.050), vec2(-0.350, 0.050));
float raTap(in sampler2D shadowMap, in vec2 uv, in float ldepth)
{
  float stored = log(max(texture2D(shadowMap, uv).r, 1e-30)) / depthC;
  return ldepth - raShadowBias > stored ? 0.0 : 1.0;
}
vec2 calcShadow(in vec4 vert, in sampler2D shadowMap, in mat4 shadowTransform,
  in float attenuation, in int shadowParallel, in float sNearZ, in float sFarZ)
{
  vec4 shadowCoord = shadowTransform * vert;
  float lit = 1.0;
  if (shadowCoord.w > 0.0)
  {
    vec2 projected = shadowCoord.xy / shadowCoord.w;
    if (projected.x >= 0.0 && projected.x <= 1.0 && projected.y >= 0.0 && projected.y <= 1.0)
    {
      float ldepth = shadowCoord.z;
      if (shadowParallel == 0) { ldepth = (shadowCoord.w - sNearZ) / (sFarZ - sNearZ); }
      float radius = raShadowRadius * raShadowTexel;
      float sum = 0.0;
      float count = 0.0;
      if (raShadowFilter == 0)
      {
        sum = raTap(shadowMap, projected, ldepth);
        count = 1.0;
      }
      else if (raShadowFilter == 1)
      {
        float n = float(raShadowBoxSize);
        for (int j = 0; j < raShadowBoxSize; ++j)
        {
          for (int i = 0; i < raShadowBoxSize; ++i)
          {
            vec2 offset = (vec2(float(i), float(j)) + 0.5) / n * 2.0 - 1.0;
            sum += raTap(shadowMap, projected + radius * offset, ldepth);
            count += 1.0;
          }
        }
      }
      else
      {
        float angle = 6.2831853 * fract(sin(dot(gl_FragCoord.xy, vec2(12.9898, 78.233))) * 43758.5453);
        mat2 rotation = mat2(cos(angle), sin(angle), -sin(angle), cos(angle));
        for (int k = 0; k < raShadowTaps; ++k)
        {
          sum += raTap(shadowMap, projected + radius * (rotation * raPoisson[k]), ldepth);
          count += 1.0;
        }
      }
      lit = sum / count;
    }
  }
  return vec2(1.0 - attenuation + attenuation * lit, 0.0);
}
)glsl";
}

vtkRAShadowMapPass::vtkRAShadowMapPass()
{
  // VTK's baker renders the light views at the window's aspect ratio, the lookup reads them at 1.
  vtkNew<vtkRAShadowMapBakerPass> baker;
  this->SetShadowMapBakerPass(baker);
  this->SetMapSize(2048);
}

void vtkRAShadowMapPass::SetMapSize(unsigned int size)
{
  if (this->ShadowMapBakerPass)
  {
    this->ShadowMapBakerPass->SetResolution(size);
    this->Modified();
  }
}

unsigned int vtkRAShadowMapPass::GetMapSize()
{
  return this->ShadowMapBakerPass ? this->ShadowMapBakerPass->GetResolution() : 0;
}

bool vtkRAShadowMapPass::PreReplaceShaderValues(std::string&,
  std::string&,
  std::string& fragmentShader,
  vtkAbstractMapper*,
  vtkProp*)
{
  this->BuildShaderCode();
  // VTK's declaration holds its exponential calcShadow() followed by the per-light uniforms:
  // keep the uniforms, put the percentage-closer function in its place.
  std::string declaration = this->FragmentDeclaration;
  const std::size_t begin = declaration.find("vec2 calcShadow(");
  const std::size_t end = declaration.find("uniform int shadowParallel");
  if (begin == std::string::npos)
  {
    vtkErrorMacro("VTK's shadow shader code has changed: no calcShadow() to replace.");
    return false;
  }
  declaration.replace(
    begin, (end == std::string::npos ? declaration.size() : end) - begin, PCFLookup);
  // Shaders that replace VTK's lighting (the scene's Gouraud mode) find the first light's shadow
  // factor under this name.
  declaration += "\n#define RA_SHADOW_FACTOR factor0.r\n";
  vtkShaderProgram::Substitute(fragmentShader, "//VTK::Light::Dec", declaration, false);
  // Normal-offset lookup: each fragment is looked up from a point moved off the surface along
  // its normal by about a filter footprint, so a curved organ does not shadow itself in the
  // taps (acne) without the large depth bias that would detach its shadows.
  std::string implementation = this->FragmentImplementation;
  vtkShaderProgram::Substitute(implementation,
    "calcShadow(vertexVC,",
    "calcShadow(vertexVC + vec4(raShadowNormalOffset * normalize(normalVCVSOutput), 0.0),",
    true);
  vtkShaderProgram::Substitute(fragmentShader, "//VTK::Light::Impl", implementation, false);
  return true;
}

bool vtkRAShadowMapPass::SetShaderParameters(vtkShaderProgram* program,
  vtkAbstractMapper* mapper,
  vtkProp* prop,
  vtkOpenGLVertexArrayObject* VAO)
{
  if (!this->Superclass::SetShaderParameters(program, mapper, prop, VAO))
  {
    return false;
  }
  if (program->IsUniformUsed("raShadowFilter"))
  {
    program->SetUniformi("raShadowFilter", this->Filter);
    program->SetUniformi("raShadowBoxSize", this->BoxSize);
    program->SetUniformi("raShadowTaps", this->JitteredTaps);
    program->SetUniformf("raShadowRadius", static_cast<float>(this->FilterRadius));
    program->SetUniformf("raShadowBias", static_cast<float>(this->DepthBias));
    program->SetUniformf("raShadowTexel", 1.0f / static_cast<float>(this->GetMapSize()));
    // A texel's size on the organs: the first light camera's footprint at its focal point.
    float texelWorld = 0;
    auto* cameras = this->ShadowMapBakerPass->GetLightCameras();
    if (cameras && !cameras->empty() && (*cameras)[0])
    {
      vtkCamera* light = (*cameras)[0];
      const double extent = light->GetParallelProjection() ? 2 * light->GetParallelScale()
                                                           : 2 * light->GetDistance() *
          std::tan(vtkMath::RadiansFromDegrees(0.5 * light->GetViewAngle()));
      texelWorld = static_cast<float>(extent / this->GetMapSize());
    }
    const double footprint = 1.5 + (this->Filter == Hard ? 0.0 : 0.5 * this->FilterRadius);
    program->SetUniformf("raShadowNormalOffset", static_cast<float>(footprint) * texelWorld);
  }
  return true;
}

void vtkRAShadowMapPass::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Filter: " << this->Filter << "\n";
  os << indent << "FilterRadius: " << this->FilterRadius << "\n";
  os << indent << "BoxSize: " << this->BoxSize << "\n";
  os << indent << "JitteredTaps: " << this->JitteredTaps << "\n";
  os << indent << "DepthBias: " << this->DepthBias << "\n";
}

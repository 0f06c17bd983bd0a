#include "vtkRAOrganTextureSource.h"

#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkUnsignedCharArray.h"

#include "RAOrganLooks.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkRAOrganTextureSource);

namespace
{
/// Deterministic lattice hash (no std::rand: same texture everywhere).
double Hash(int x, int y, unsigned int seed)
{
  std::uint32_t h = static_cast<std::uint32_t>(x) * 374761393u +
    static_cast<std::uint32_t>(y) * 668265263u + seed * 2246822519u;
  h = (h ^ (h >> 13)) * 1274126177u;
  h ^= h >> 16;
  return h / 4294967295.0;
}

/// Smooth value noise on a lattice of \a period cells, periodic in both directions.
double ValueNoise(double u, double v, int period, unsigned int seed)
{
  const double x = u * period, y = v * period;
  const int x0 = static_cast<int>(std::floor(x)), y0 = static_cast<int>(std::floor(y));
  const double fx = x - x0, fy = y - y0;
  auto wrap = [period](int i) { return ((i % period) + period) % period; };
  auto smooth = [](double t) { return t * t * t * (t * (t * 6 - 15) + 10); };
  const double a = Hash(wrap(x0), wrap(y0), seed), b = Hash(wrap(x0 + 1), wrap(y0), seed);
  const double c = Hash(wrap(x0), wrap(y0 + 1), seed), d = Hash(wrap(x0 + 1), wrap(y0 + 1), seed);
  const double sx = smooth(fx), sy = smooth(fy);
  return (a + (b - a) * sx) + ((c + (d - c) * sx) - (a + (b - a) * sx)) * sy;
}

/// Distances from (u, v) to the nearest and the second-nearest feature point of a periodic
/// Worley lattice of \a period cells, one jittered point per cell, in cell widths.
void CellDistances(double u, double v, int period, unsigned int seed, double& f1, double& f2)
{
  // Feature points stay in the middle 80% of their cell: no two cells' points coincide.
  constexpr double Jitter = 0.8;
  const double x = u * period, y = v * period;
  const int cx = static_cast<int>(std::floor(x)), cy = static_cast<int>(std::floor(y));
  auto wrap = [period](int i) { return ((i % period) + period) % period; };
  f1 = f2 = 1e9;
  for (int dy = -1; dy <= 1; ++dy)
  {
    for (int dx = -1; dx <= 1; ++dx)
    {
      const int nx = cx + dx, ny = cy + dy;
      const double px = nx + 0.5 + Jitter * (Hash(wrap(nx), wrap(ny), seed) - 0.5);
      const double py = ny + 0.5 + Jitter * (Hash(wrap(nx), wrap(ny), seed + 1u) - 0.5);
      const double d = std::hypot(px - x, py - y);
      if (d < f1)
      {
        f2 = f1;
        f1 = d;
      }
      else if (d < f2)
      {
        f2 = d;
      }
    }
  }
}

double SmoothStep(double edge0, double edge1, double x)
{
  const double t = std::min(1.0, std::max(0.0, (x - edge0) / (edge1 - edge0)));
  return t * t * (3 - 2 * t);
}
}

vtkRAOrganTextureSource::vtkRAOrganTextureSource()
{
  this->SetNumberOfInputPorts(0);
  this->SetNumberOfOutputPorts(2);
}

void vtkRAOrganTextureSource::GetOrganColor(const char* organ, double rgb[3])
{
  const ra::OrganLook& look = ra::FindOrganLook(organ ? organ : "");
  std::copy(look.Color, look.Color + 3, rgb);
}

const char* vtkRAOrganTextureSource::GetLookName(const char* name)
{
  return ra::FindOrganLook(name ? name : "").Name.c_str();
}

double vtkRAOrganTextureSource::GetOrganRoughness(const char* organ)
{
  return ra::FindOrganLook(organ ? organ : "").Roughness;
}

double vtkRAOrganTextureSource::GetOrganSpecular(const char* organ)
{
  return ra::FindOrganLook(organ ? organ : "").Specular;
}

double vtkRAOrganTextureSource::GetOrganOpacity(const char* organ)
{
  return ra::FindOrganLook(organ ? organ : "").Opacity;
}

vtkImageData* vtkRAOrganTextureSource::GetColorOutput()
{
  return vtkImageData::SafeDownCast(this->GetOutputDataObject(0));
}

vtkImageData* vtkRAOrganTextureSource::GetNormalOutput()
{
  return vtkImageData::SafeDownCast(this->GetOutputDataObject(1));
}

int vtkRAOrganTextureSource::RequestInformation(vtkInformation*,
  vtkInformationVector**,
  vtkInformationVector* outputVector)
{
  const int extent[6] = { 0, this->Size - 1, 0, this->Size - 1, 0, 0 };
  for (int port = 0; port < 2; ++port)
  {
    vtkInformation* info = outputVector->GetInformationObject(port);
    info->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
    vtkDataObject::SetPointDataActiveScalarInfo(info, VTK_UNSIGNED_CHAR, 3);
  }
  return 1;
}

int vtkRAOrganTextureSource::RequestData(vtkInformation*,
  vtkInformationVector**,
  vtkInformationVector* outputVector)
{
  const ra::OrganLook& look = ra::FindOrganLook(this->Organ);
  const int n = this->Size;
  // Lobules: cells of a Worley lattice this many times finer than the coarsest octave (a 60 mm
  // tile of a liver's look gets lobules about 2 mm across), their outline bent by a noise of the
  // same scale so that they are not a lattice. Each cell is a low dome (rising over this share
  // of a cell width from its border: a gentle relief, not cracks); the colour darkens along the
  // border, over a narrower line, by a share of the lobule weight.
  constexpr int LobulesPerCell = 8;
  constexpr double Bend = 0.35, DomeWidth = 0.45, BorderWidth = 0.08, BorderDarkening = 0.15;
  // The mottle's relief against the lobules': its slopes spread over a whole octave's cell, so it
  // needs more height to tilt the surface as visibly (at arm's length, where mipmaps have
  // averaged the lobules away, the surface still reads as uneven tissue).
  constexpr double MottleRelief = 6;
  const int fine = look.BaseFrequency * LobulesPerCell;
  // Two fields: the mottle (fractal sum of five octaves of value noise, Perlin's), which shades
  // the colour, and the lobule relief, which with it makes the height of the normal map.
  std::vector<double> mottle(static_cast<std::size_t>(n) * n), dome(mottle.size()),
    border(mottle.size());
  for (int j = 0; j < n; ++j)
  {
    for (int i = 0; i < n; ++i)
    {
      const double u = (i + 0.5) / n, v = (j + 0.5) / n;
      double h = 0, amplitude = 0.5;
      int period = look.BaseFrequency;
      for (int octave = 0; octave < 5; ++octave)
      {
        h += amplitude * ValueNoise(u, v, period, this->Seed + octave * 7919u);
        amplitude *= 0.5;
        period *= 2;
      }
      const double wu = u + Bend / fine * (ValueNoise(u, v, fine, this->Seed + 31u) - 0.5);
      const double wv = v + Bend / fine * (ValueNoise(u, v, fine, this->Seed + 57u) - 0.5);
      double f1, f2;
      CellDistances(wu, wv, fine, this->Seed + 104729u, f1, f2);
      const std::size_t id = i + static_cast<std::size_t>(n) * j;
      mottle[id] = h;
      dome[id] = SmoothStep(0.0, DomeWidth, f2 - f1);
      border[id] = 1.0 - SmoothStep(0.0, BorderWidth, f2 - f1);
    }
    this->UpdateProgress(0.5 * (j + 1) / n);
  }
  const auto range = std::minmax_element(mottle.begin(), mottle.end());
  const double lo = *range.first, span = std::max(1e-9, *range.second - lo);
  std::vector<double> height(mottle.size());
  for (std::size_t k = 0; k < mottle.size(); ++k)
  {
    mottle[k] = (mottle[k] - lo) / span;
    height[k] = MottleRelief * (1 - look.Lobules) * mottle[k] + look.Lobules * dome[k];
  }

  vtkImageData* outputs[2] = { this->GetColorOutput(), this->GetNormalOutput() };
  vtkNew<vtkUnsignedCharArray> color, normal;
  color->SetName("color");
  normal->SetName("normal");
  for (auto* array : { color.GetPointer(), normal.GetPointer() })
  {
    array->SetNumberOfComponents(3);
    array->SetNumberOfTuples(static_cast<vtkIdType>(n) * n);
  }
  auto at = [&](int i, int j)
  { return height[((i + n) % n) + static_cast<std::size_t>(n) * ((j + n) % n)]; };
  // Relief in height units per texel, size-free.
  const double depth = this->BumpDepth * look.NormalStrength * n / 64.0;
  for (int j = 0; j < n; ++j)
  {
    for (int i = 0; i < n; ++i)
    {
      const vtkIdType id = i + static_cast<vtkIdType>(n) * j;
      const double shade = (1.0 + look.Variation * (mottle[id] - 0.5) * 2) *
        (1.0 - BorderDarkening * look.Lobules * border[id]);
      for (int c = 0; c < 3; ++c)
      {
        const double value = std::min(1.0, std::max(0.0, look.Color[c] * shade));
        color->SetTypedComponent(id, c, static_cast<unsigned char>(std::lround(255 * value)));
      }
      // Central differences of the periodic height field; tangent space z up.
      const double dx = (at(i + 1, j) - at(i - 1, j)) * 0.5 * depth;
      const double dy = (at(i, j + 1) - at(i, j - 1)) * 0.5 * depth;
      double nv[3] = { -dx, -dy, 1.0 };
      const double len = std::sqrt(nv[0] * nv[0] + nv[1] * nv[1] + nv[2] * nv[2]);
      for (int c = 0; c < 3; ++c)
      {
        normal->SetTypedComponent(
          id, c, static_cast<unsigned char>(std::lround(127.5 * (nv[c] / len + 1))));
      }
    }
  }
  vtkUnsignedCharArray* arrays[2] = { color, normal };
  for (int port = 0; port < 2; ++port)
  {
    outputs[port]->SetExtent(0, n - 1, 0, n - 1, 0, 0);
    outputs[port]->GetPointData()->SetScalars(arrays[port]);
  }
  this->UpdateProgress(1.0);
  return 1;
}

void vtkRAOrganTextureSource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Organ: " << this->Organ << "\n";
  os << indent << "Size: " << this->Size << "\n";
  os << indent << "Seed: " << this->Seed << "\n";
  os << indent << "BumpDepth: " << this->BumpDepth << "\n";
}

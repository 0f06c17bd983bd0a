#include "vtkRAOrganTextureSource.h"

#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkUnsignedCharArray.h"

#include "vtkRAOrganLookTable.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkRAOrganTextureSource);

namespace
{
struct Look
{
  std::string Organ;
  std::vector<std::string> Match;
  double Color[3];   // base colour, sRGB
  double Variation;  // colour change from hollow to crest
  double Lobules;    // weight of the fine ridge pattern
  int BaseFrequency; // lattice cells across the tile, coarsest octave
  double Roughness;  // glTF metallic-roughness
};

std::string Lower(std::string s)
{
  std::transform(s.begin(),
    s.end(),
    s.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

/// The looks of Resources/organ-looks.json (compiled in), in the table's order; the last one
/// (no match words) is the fallback.
const std::vector<Look>& Looks()
{
  static const std::vector<Look> looks = []()
  {
    std::vector<Look> table;
    const nlohmann::json parsed = nlohmann::json::parse(RAOrganLookTable);
    for (const auto& row : parsed.at("looks"))
    {
      Look look;
      look.Organ = row["name"].get<std::string>();
      for (const auto& word : row["match"])
      {
        look.Match.push_back(Lower(word.get<std::string>()));
      }
      for (int c = 0; c < 3; ++c)
      {
        look.Color[c] = row["color"][c].get<double>();
      }
      look.Variation = row["variation"].get<double>();
      look.Lobules = row["lobules"].get<double>();
      look.BaseFrequency = row["base_frequency"].get<int>();
      look.Roughness = row["roughness"].get<double>();
      table.push_back(look);
    }
    return table;
  }();
  return looks;
}

/// The look a name asks for: the first whose match words it contains, case-insensitively
/// ("Liver", "ts-liver/model.vtp" -> liver; "kidney_left" -> kidney), else the fallback.
const Look& LookOf(const std::string& name)
{
  const std::string organ = Lower(name);
  const std::vector<Look>& looks = Looks();
  for (const Look& look : looks)
  {
    if (look.Organ == organ)
    {
      return look;
    }
  }
  for (const Look& look : looks)
  {
    for (const std::string& word : look.Match)
    {
      if (organ.find(word) != std::string::npos)
      {
        return look;
      }
    }
  }
  return looks.back();
}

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
}

vtkRAOrganTextureSource::vtkRAOrganTextureSource()
{
  this->SetNumberOfInputPorts(0);
  this->SetNumberOfOutputPorts(2);
}

void vtkRAOrganTextureSource::GetOrganColor(const char* organ, double rgb[3])
{
  const Look& look = LookOf(organ ? organ : "");
  std::copy(look.Color, look.Color + 3, rgb);
}

const char* vtkRAOrganTextureSource::GetLookName(const char* name)
{
  return LookOf(name ? name : "").Organ.c_str();
}

double vtkRAOrganTextureSource::GetOrganRoughness(const char* organ)
{
  return LookOf(organ ? organ : "").Roughness;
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
  const Look& look = LookOf(this->Organ);
  const int n = this->Size;
  // The height field: fractal sum of five octaves plus fine ridges (|noise - 0.5| inverted).
  std::vector<double> height(static_cast<std::size_t>(n) * n);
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
      // Ridges of a domain-warped noise: rounded, cell-like lobules instead of the lattice's
      // axis-aligned maze (the warp is periodic too, so the tile still wraps).
      const int fine = look.BaseFrequency * 8;
      const double wu = u + 0.6 / fine * (ValueNoise(u, v, fine, this->Seed + 31u) - 0.5);
      const double wv = v + 0.6 / fine * (ValueNoise(u, v, fine, this->Seed + 57u) - 0.5);
      const double ridge =
        1.0 - 2.0 * std::abs(ValueNoise(wu, wv, fine, this->Seed + 104729u) - 0.5);
      height[i + static_cast<std::size_t>(n) * j] =
        (1 - look.Lobules) * h + look.Lobules * ridge * ridge;
    }
    this->UpdateProgress(0.5 * (j + 1) / n);
  }
  const auto range = std::minmax_element(height.begin(), height.end());
  const double lo = *range.first, span = std::max(1e-9, *range.second - lo);
  for (double& h : height)
  {
    h = (h - lo) / span;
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
  const double depth = this->BumpDepth * n / 64.0; // relief in height units per texel, size-free
  for (int j = 0; j < n; ++j)
  {
    for (int i = 0; i < n; ++i)
    {
      const vtkIdType id = i + static_cast<vtkIdType>(n) * j;
      const double h = at(i, j);
      const double shade = 1.0 + look.Variation * (h - 0.5) * 2;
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

#include "vtkRAOrganPreset.h"

#include "vtkObjectFactory.h"
#include "vtkRAOrganPresetTable.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>

vtkStandardNewMacro(vtkRAOrganPreset);

namespace
{
const char* const BuiltInNames[] = { "liver", "gallbladder", "generic" };
}

vtkRAOrganPreset::vtkRAOrganPreset()
{
  this->Load("generic");
}

vtkRAOrganPreset::~vtkRAOrganPreset()
{
  this->SetName(nullptr);
  this->SetDescription(nullptr);
  this->SetMethod(nullptr);
}

int vtkRAOrganPreset::GetNumberOfBuiltInPresets()
{
  return 3;
}

const char* vtkRAOrganPreset::GetBuiltInPresetName(int i)
{
  return i >= 0 && i < 3 ? BuiltInNames[i] : nullptr;
}

bool vtkRAOrganPreset::Load(const char* organ)
{
  std::string name = organ ? organ : "generic";
  std::transform(name.begin(),
    name.end(),
    name.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  const bool own =
    std::find(std::begin(BuiltInNames), std::end(BuiltInNames), name) != std::end(BuiltInNames);
  if (!this->LoadFromJSON(RAOrganPresetTable, own ? name.c_str() : "generic"))
  {
    return false;
  }
  this->SetName(name.c_str());
  return own && name != "generic";
}

bool vtkRAOrganPreset::LoadFromJSON(const char* json, const char* organ)
{
  const nlohmann::json table = nlohmann::json::parse(json ? json : "", nullptr, false);
  if (table.is_discarded() || !table.is_object())
  {
    vtkErrorMacro("The organ preset table is not a JSON object.");
    return false;
  }
  if (!organ || !table.contains(organ))
  {
    vtkErrorMacro("The organ preset table has no row \"" << (organ ? organ : "") << "\".");
    return false;
  }
  const nlohmann::json& row = table[organ];
  try
  {
    const auto window = row.at("intensity_window").get<std::array<double, 2>>();
    const auto volume = row.at("expected_volume_ml").get<std::array<double, 2>>();
    const double smoothing = row.at("smoothing_sigma_mm").get<double>();
    const double sampling = row.at("sampling_radius_mm").get<double>();
    const double opening = row.at("opening_radius_mm").get<double>();
    const double closing = row.at("closing_radius_mm").get<double>();
    const std::string method = row.at("method").get<std::string>();
    const double tilt = row.value("maximum_wall_tilt_deg", 60.0);
    if (window[0] >= window[1] || volume[0] > volume[1] || volume[0] < 0 || smoothing < 0 ||
      sampling <= 0 || opening < 0 || closing < 0 ||
      (method != "propagation" && method != "deformation"))
    {
      vtkErrorMacro("Organ preset \"" << organ << "\" has an empty window or volume range, a "
                                      << "negative length or an unknown method.");
      return false;
    }
    if (!(tilt > 0 && tilt < 90))
    {
      vtkErrorMacro("Organ preset \"" << organ << "\": maximum_wall_tilt_deg " << tilt
                                      << " is not between 0 and 90 degrees.");
      return false;
    }
    this->LowerIntensity = window[0];
    this->UpperIntensity = window[1];
    this->MinimumVolume = volume[0];
    this->MaximumVolume = volume[1];
    this->SmoothingSigma = smoothing;
    this->SamplingRadius = sampling;
    this->OpeningRadius = opening;
    this->ClosingRadius = closing;
    this->MaximumWallTilt = tilt;
    this->SetMethod(method.c_str());
    this->SetDescription(row.value("description", std::string()).c_str());
    this->SetName(organ);
  }
  catch (const nlohmann::json::exception& e)
  {
    vtkErrorMacro("Organ preset \"" << organ << "\": " << e.what());
    return false;
  }
  this->Modified();
  return true;
}

void vtkRAOrganPreset::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Name: " << (this->Name ? this->Name : "(none)") << "\n";
  os << indent << "Method: " << (this->Method ? this->Method : "(none)") << "\n";
  os << indent << "LowerIntensity: " << this->LowerIntensity << "\n";
  os << indent << "UpperIntensity: " << this->UpperIntensity << "\n";
  os << indent << "MinimumVolume: " << this->MinimumVolume << "\n";
  os << indent << "MaximumVolume: " << this->MaximumVolume << "\n";
  os << indent << "SmoothingSigma: " << this->SmoothingSigma << "\n";
  os << indent << "SamplingRadius: " << this->SamplingRadius << "\n";
  os << indent << "OpeningRadius: " << this->OpeningRadius << "\n";
  os << indent << "MaximumWallTilt: " << this->MaximumWallTilt << "\n";
  os << indent << "ClosingRadius: " << this->ClosingRadius << "\n";
}

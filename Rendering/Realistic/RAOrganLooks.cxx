#include "RAOrganLooks.h"

#include "vtkRAOrganLookTable.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>

namespace
{
std::string Lower(std::string s)
{
  std::transform(s.begin(),
    s.end(),
    s.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

/// The table's rows in its order; the last one (no match words) is the fallback.
const std::vector<ra::OrganLook>& Looks()
{
  static const std::vector<ra::OrganLook> looks = []()
  {
    std::vector<ra::OrganLook> table;
    const nlohmann::json parsed = nlohmann::json::parse(RAOrganLookTable);
    for (const auto& row : parsed.at("looks"))
    {
      ra::OrganLook look;
      look.Name = row.at("name").get<std::string>();
      for (const auto& word : row.at("match"))
      {
        look.Match.push_back(Lower(word.get<std::string>()));
      }
      for (int c = 0; c < 3; ++c)
      {
        look.Color[c] = row.at("color").at(c).get<double>();
      }
      look.Variation = row.at("variation").get<double>();
      look.Lobules = row.at("lobules").get<double>();
      look.BaseFrequency = row.at("base_frequency").get<int>();
      look.Roughness = row.at("roughness").get<double>();
      look.Specular = row.at("specular").get<double>();
      look.NormalStrength = row.at("normal_strength").get<double>();
      look.Opacity = row.at("opacity").get<double>();
      table.push_back(look);
    }
    return table;
  }();
  return looks;
}
}

const ra::OrganLook& ra::FindOrganLook(const std::string& name)
{
  const std::string organ = Lower(name);
  const std::vector<OrganLook>& looks = Looks();
  for (const OrganLook& look : looks)
  {
    if (look.Name == organ)
    {
      return look;
    }
  }
  for (const OrganLook& look : looks)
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

double ra::SpecularPowerOf(const OrganLook& look)
{
  constexpr double Sharpest = 256, Broadest = 4;
  const double a = std::max(1e-3, look.Roughness * look.Roughness);
  return std::min(Sharpest, std::max(Broadest, 2 / (a * a) - 2));
}

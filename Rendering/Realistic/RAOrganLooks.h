// How each kind of tissue looks: the rows of Resources/organ-looks.json (compiled in), for the
// VTK views, the report pictures and the exports alike.
#ifndef RAOrganLooks_h
#define RAOrganLooks_h

#include "RapidAnatomyRenderingRealisticModule.h"

#include <string>
#include <vector>

namespace ra
{
struct OrganLook
{
  std::string Name;
  std::vector<std::string> Match; // lower-case words an organ's name may contain
  double Color[3];                // base colour, sRGB in [0, 1]
  double Variation;               // colour change from hollow to crest of the texture
  double Lobules;                 // weight of the lobule cells in the texture
  int BaseFrequency;              // lattice cells across the tile, coarsest octave
  double Roughness;               // glTF metallic-roughness (wet, glossy tissue low)
  double Specular;                // strength of the wet film's highlight
  double NormalStrength;          // relief of the normal map (1: the texture's own)
  double Opacity;                 // 1 opaque; below, translucent
};

/// The look a name asks for: the look of that name, else the first whose match words the name
/// contains, case-insensitively ("kidney_left" -> kidney, "ts-liver/model.vtp" -> liver), else
/// the last row (a neutral tissue).
RAPIDANATOMYRENDERINGREALISTIC_EXPORT const OrganLook& FindOrganLook(const std::string& name);

/// Blinn-Phong exponent of a look's highlight: the lobe as wide as the microfacet lobe of its
/// roughness (n = 2 / a^2 - 2 with a = roughness^2, the usual correspondence), within [4, 256].
RAPIDANATOMYRENDERINGREALISTIC_EXPORT double SpecularPowerOf(const OrganLook& look);
}

#endif

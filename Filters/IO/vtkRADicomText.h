// Parsing of DICOM text values shared by the readers of this module (private header).
#ifndef vtkRADicomText_h
#define vtkRADicomText_h

#include <algorithm>
#include <sstream>
#include <string>
#include <vector>

namespace vtkRADicomText
{
/// A multi-valued Decimal String ("1.5\-20\3") as numbers; empty on anything unparsable.
inline std::vector<double> ParseDecimals(const std::string& text)
{
  std::string s(text);
  std::replace(s.begin(), s.end(), '\\', ' ');
  std::istringstream in(s);
  std::vector<double> values;
  double v;
  while (in >> v)
  {
    values.push_back(v);
  }
  return values;
}
}

#endif

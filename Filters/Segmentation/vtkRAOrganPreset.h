/**
 * \class vtkRAOrganPreset
 * \brief Segmentation settings of an organ (paper §3, §7): intensity window, expected volume,
 * smoothing, morphology radii and the segmentation method the paper picks for it.
 *
 * The table lives in Resources/organ-presets.json and is compiled into the library, so no file
 * is looked up at run time. Load("liver") and Load("gallbladder") read their rows; any other name
 * loads the "generic" soft-tissue row (and keeps the given name). LoadFromJSON() reads a row
 * from a user's table in the same format.
 */
#ifndef vtkRAOrganPreset_h
#define vtkRAOrganPreset_h

#include "RapidAnatomyFiltersSegmentationModule.h"
#include "vtkObject.h"

#include <string>

class RAPIDANATOMYFILTERSSEGMENTATION_EXPORT vtkRAOrganPreset : public vtkObject
{
public:
  static vtkRAOrganPreset* New();
  vtkTypeMacro(vtkRAOrganPreset, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Loads the built-in row of \a organ (case-insensitive), or the generic row for an organ
  /// without one. Returns true when the organ has a row of its own.
  bool Load(const char* organ);

  /// Loads row \a organ of a JSON table (the format of Resources/organ-presets.json). Returns
  /// false, with an error, when the text does not parse or lacks the row or a field.
  bool LoadFromJSON(const char* json, const char* organ);

  /// The organs of the built-in table ("liver", "gallbladder", "generic").
  static int GetNumberOfBuiltInPresets();
  static const char* GetBuiltInPresetName(int i);

  vtkGetStringMacro(Name);
  vtkGetStringMacro(Description);
  /// "propagation" or "deformation".
  vtkGetStringMacro(Method);
  vtkGetMacro(LowerIntensity, double);
  vtkGetMacro(UpperIntensity, double);
  vtkGetMacro(MinimumVolume, double);
  vtkGetMacro(MaximumVolume, double);
  vtkGetMacro(SmoothingSigma, double);
  vtkGetMacro(SamplingRadius, double);
  vtkGetMacro(OpeningRadius, double);
  vtkGetMacro(ClosingRadius, double);
  /// How far from the scan axis the organ's walls lean, degrees (propagation's slice-to-slice
  /// boundary shift is the slice gap times its tangent).
  vtkGetMacro(MaximumWallTilt, double);

protected:
  vtkRAOrganPreset();
  ~vtkRAOrganPreset() override;

  vtkSetStringMacro(Name);
  vtkSetStringMacro(Description);
  vtkSetStringMacro(Method);

  char* Name = nullptr;
  char* Description = nullptr;
  char* Method = nullptr;
  double LowerIntensity = -60;
  double UpperIntensity = 250;
  double MinimumVolume = 1;
  double MaximumVolume = 5000;
  double SmoothingSigma = 1.5;
  double SamplingRadius = 50;
  double OpeningRadius = 3;
  double ClosingRadius = 3;
  double MaximumWallTilt = 60;

private:
  vtkRAOrganPreset(const vtkRAOrganPreset&) = delete;
  void operator=(const vtkRAOrganPreset&) = delete;
};

#endif

#include "vtkRAOrganSegmentation.h"

#include "vtkRAOrganPreset.h"

#include "vtkDataObject.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"

void vtkRAOrganSegmentation::SetPreset(vtkRAOrganPreset* preset)
{
  if (!preset)
  {
    return;
  }
  this->SetLowerIntensity(preset->GetLowerIntensity());
  this->SetUpperIntensity(preset->GetUpperIntensity());
  this->SetSmoothingSigma(preset->GetSmoothingSigma());
}

int vtkRAOrganSegmentation::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  return 1;
}

int vtkRAOrganSegmentation::FillOutputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), port == 0 ? "vtkImageData" : "vtkPolyData");
  return 1;
}

int vtkRAOrganSegmentation::RequestInformation(vtkInformation*,
  vtkInformationVector**,
  vtkInformationVector* outputVector)
{
  vtkDataObject::SetPointDataActiveScalarInfo(
    outputVector->GetInformationObject(0), VTK_UNSIGNED_CHAR, 1);
  return 1;
}

void vtkRAOrganSegmentation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "LowerIntensity: " << this->LowerIntensity << "\n";
  os << indent << "UpperIntensity: " << this->UpperIntensity << "\n";
  os << indent << "SmoothingSigma: " << this->SmoothingSigma << "\n";
  os << indent << "SegmentedVolume: " << this->SegmentedVolume << "\n";
}

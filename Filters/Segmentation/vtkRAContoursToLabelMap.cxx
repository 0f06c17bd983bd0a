#include "vtkRAContoursToLabelMap.h"

#include "RASliceRaster.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"

vtkStandardNewMacro(vtkRAContoursToLabelMap);

vtkRAContoursToLabelMap::vtkRAContoursToLabelMap()
{
  this->SetNumberOfInputPorts(2);
}

void vtkRAContoursToLabelMap::SetContoursConnection(vtkAlgorithmOutput* output)
{
  this->SetInputConnection(1, output);
}

void vtkRAContoursToLabelMap::SetContoursData(vtkPolyData* contours)
{
  this->SetInputData(1, contours);
}

int vtkRAContoursToLabelMap::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), port == 0 ? "vtkImageData" : "vtkPolyData");
  return 1;
}

int vtkRAContoursToLabelMap::RequestData(vtkInformation*,
  vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  vtkImageData* labels = vtkImageData::GetData(inputVector[0]);
  vtkPolyData* contours = vtkPolyData::GetData(inputVector[1]);
  vtkImageData* output = vtkImageData::GetData(outputVector);
  this->ReplacedSlices = 0;
  if (!labels->GetPointData()->GetScalars())
  {
    vtkErrorMacro("The label map has no voxel values.");
    return 0;
  }
  std::map<int, std::vector<std::uint8_t>> slices;
  const std::string problem = ra::seg::RasterizeContours(contours, labels, slices);
  if (!problem.empty())
  {
    vtkErrorMacro("Cannot write the contours into the label map: " << problem << ".");
    return 0;
  }
  output->DeepCopy(labels);
  int dims[3];
  output->GetDimensions(dims);
  vtkDataArray* values = output->GetPointData()->GetScalars();
  const vtkIdType sliceSize = static_cast<vtkIdType>(dims[0]) * dims[1];
  for (const auto& slice : slices)
  {
    const vtkIdType offset = sliceSize * slice.first;
    for (vtkIdType n = 0; n < sliceSize; ++n)
    {
      if (slice.second[n])
      {
        values->SetTuple1(offset + n, this->Label);
      }
      else if (values->GetTuple1(offset + n) == this->Label)
      {
        values->SetTuple1(offset + n, 0);
      }
    }
    ++this->ReplacedSlices;
  }
  values->Modified();
  return 1;
}

void vtkRAContoursToLabelMap::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Label: " << this->Label << "\n";
  os << indent << "ReplacedSlices: " << this->ReplacedSlices << "\n";
}

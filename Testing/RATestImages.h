// Reading test images, shared by the reconstruction data tests.
#ifndef RATestImages_h
#define RATestImages_h

#include "RATestSupport.h"

#include "vtkRAMedicalImageReader.h"

namespace ratest
{
/// An image of ../shared/data, read with the project's own reader.
inline vtkSmartPointer<vtkImageData> ReadImage(const std::string& relative)
{
  vtkNew<vtkRAMedicalImageReader> reader;
  reader->SetFileName(Data(relative).c_str());
  reader->Update();
  return reader->GetOutput();
}
}

#endif

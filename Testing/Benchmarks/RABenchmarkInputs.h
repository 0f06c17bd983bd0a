// The inputs the benchmark programs share: an image read as the tool reads it, and the phantom's
// label map at a scanner's sampling, written for the tool to read.
#ifndef RABenchmarkInputs_h
#define RABenchmarkInputs_h

#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkRAAbdominalPhantomSource.h"
#include "vtkRAMedicalImageReader.h"
#include "vtkRAMedicalImageWriter.h"
#include "vtkSmartPointer.h"

#include <string>

namespace rabench
{
inline vtkSmartPointer<vtkImageData> ReadImage(const std::string& path)
{
  vtkNew<vtkRAMedicalImageReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  return reader->GetOutput();
}

/// The phantom's label map, 512 x 512 pixels of 0.75 mm and \a slices slices \a gap mm apart,
/// written to \a path; \a path.
inline std::string WritePhantomLabels(const std::string& path, int slices, double gap)
{
  vtkNew<vtkRAAbdominalPhantomSource> phantom;
  phantom->SetDimensions(512, 512);
  phantom->SetPixelSpacing(0.75);
  phantom->SetNumberOfSlices(slices);
  phantom->SetSliceSpacing(gap);
  phantom->Update();
  vtkNew<vtkRAMedicalImageWriter> writer;
  writer->SetFileName(path.c_str());
  writer->SetInputData(phantom->GetOutput(1));
  writer->Write();
  return path;
}
}

#endif

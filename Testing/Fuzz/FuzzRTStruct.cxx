// vtkRARTStructReader on arbitrary bytes: the header pass, then every ROI it lists.
#include "RAFuzz.h"

#include "vtkNew.h"
#include "vtkRARTStructReader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  rafuzz::Quiet();
  const std::string path = rafuzz::Write(data, size, "rtstruct.dcm");
  vtkNew<vtkRARTStructReader> reader;
  reader->SetFileName(path.c_str());
  reader->UpdateInformation();
  for (int i = 0; i < reader->GetNumberOfROIs() && i < 8; ++i)
  {
    reader->SetROIName(reader->GetROINameByIndex(i));
    reader->Modified();
    reader->Update();
  }
  return 0;
}

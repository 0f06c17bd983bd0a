// vtkRAMedicalImageReader on a folder holding the bytes as one DICOM file and the same bytes
// with their last byte flipped (a series of two, as the reader needs).
#include "RAFuzz.h"

#include "vtkNew.h"
#include "vtkRAMedicalImageReader.h"

#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  rafuzz::Quiet();
  if (size < 1)
  {
    return 0;
  }
  const std::string first = rafuzz::Write(data, size, "series/slice1");
  std::vector<uint8_t> second(data, data + size);
  second.back() ^= 1;
  rafuzz::Write(second.data(), second.size(), "series/slice2");
  vtkNew<vtkRAMedicalImageReader> reader;
  reader->SetFileName(std::filesystem::path(first).parent_path().c_str());
  reader->Update();
  return 0;
}

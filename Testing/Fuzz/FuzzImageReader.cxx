// vtkRAMedicalImageReader on arbitrary bytes as NIfTI, gzipped NIfTI, NRRD or MetaImage (the first
// byte picks which; the rest is the file).
#include "RAFuzz.h"

#include "vtkNew.h"
#include "vtkRAMedicalImageReader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  rafuzz::Quiet();
  if (size < 1)
  {
    return 0;
  }
  static const char* const names[] = { "image.nii", "image.nii.gz", "image.nrrd", "image.mha" };
  const std::string path = rafuzz::Write(data + 1, size - 1, names[data[0] % 4]);
  vtkNew<vtkRAMedicalImageReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  return 0;
}

// vtkRALabelMapToContours on a label map made of the bytes: three bytes of dimensions (1-16 each),
// one of spacing, one label to contour, then the voxels.
#include "RAFuzz.h"

#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkRALabelMapToContours.h"
#include "vtkUnsignedCharArray.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  rafuzz::Quiet();
  if (size < 5)
  {
    return 0;
  }
  const int nx = 1 + data[0] % 16, ny = 1 + data[1] % 16, nz = 1 + data[2] % 16;
  const double spacing = 0.25 + (data[3] % 16) * 0.25;
  const int label = data[4] % 4;
  vtkNew<vtkImageData> image;
  image->SetDimensions(nx, ny, nz);
  image->SetSpacing(spacing, spacing, 2 * spacing);
  image->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  auto* voxels = static_cast<unsigned char*>(image->GetScalarPointer());
  for (vtkIdType i = 0; i < static_cast<vtkIdType>(nx) * ny * nz; ++i)
  {
    const size_t at = 5 + static_cast<size_t>(i);
    voxels[i] = at < size ? data[at] % 4 : 0;
  }
  vtkNew<vtkRALabelMapToContours> contours;
  contours->SetInputData(image);
  contours->SetLabel(label);
  contours->Update();
  return 0;
}

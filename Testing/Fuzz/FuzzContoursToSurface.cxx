// vtkRAPlanarContoursToSurface on contours made of the bytes: a slice count, then per slice a
// loop count and per loop a point count and points (signed bytes, a millimetre each), on slices
// 3 mm apart: crossings, touches, duplicates and degenerate loops all come out of it.
#include "RAFuzz.h"

#include "vtkCellArray.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkRAPlanarContoursToSurface.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  rafuzz::Quiet();
  size_t at = 0;
  auto next = [&]() -> int { return at < size ? data[at++] : 0; };
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> lines;
  const int slices = 1 + next() % 6;
  for (int s = 0; s < slices && at < size; ++s)
  {
    const int loops = 1 + next() % 3;
    for (int l = 0; l < loops && at < size; ++l)
    {
      const int n = 3 + next() % 24;
      const vtkIdType first = points->GetNumberOfPoints();
      lines->InsertNextCell(n + 1);
      for (int i = 0; i < n; ++i)
      {
        const double x = static_cast<int8_t>(next()), y = static_cast<int8_t>(next());
        lines->InsertCellPoint(points->InsertNextPoint(x, y, 3.0 * s));
      }
      lines->InsertCellPoint(first);
    }
  }
  vtkNew<vtkPolyData> contours;
  contours->SetPoints(points);
  contours->SetLines(lines);
  vtkNew<vtkRAPlanarContoursToSurface> surface;
  surface->SetInputData(contours);
  surface->SetPointSpacing(1.0);
  surface->Update();
  return 0;
}

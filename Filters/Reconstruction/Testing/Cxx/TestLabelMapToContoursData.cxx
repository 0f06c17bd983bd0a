// vtkRALabelMapToContours on the TotalSegmentator masks: contours rasterised back on the CT's own
// grid match the label slice by slice (Dice), sit on the liver in the CT, and never cross.
#include "RAContourChecks.h"
#include "RATestImages.h"

#include "vtkRALabelMapToContours.h"

#include "vtkMatrix3x3.h"
#include "vtkPointData.h"

namespace
{
using ratest::ReadImage;

struct Fidelity
{
  double Dice;
  double WorstSliceDice;
  double MeanHU;
  int Crossings;
};

Fidelity Measure(const std::string& maskFile)
{
  vtkSmartPointer<vtkImageData> ct = ReadImage("totalseg-abdomen-3mm/ct.nii.gz");
  vtkSmartPointer<vtkImageData> mask = ReadImage(maskFile);
  vtkNew<vtkRALabelMapToContours> filter;
  filter->SetInputData(mask);
  filter->Update();
  vtkPolyData* contours = filter->GetOutput();
  std::vector<int> sliceOfCell;
  for (vtkIdType c = 0; c < contours->GetNumberOfCells(); ++c)
  {
    sliceOfCell.push_back(
      static_cast<int>(contours->GetCellData()->GetArray("SliceIndex")->GetComponent(c, 0)));
  }
  int dims[3];
  ct->GetDimensions(dims);
  auto* m = static_cast<unsigned char*>(mask->GetScalarPointer());
  auto* hu = static_cast<int*>(ct->GetScalarPointer());
  size_t both = 0, a = 0, b = 0;
  double huSum = 0, worst = 1.0;
  for (int k = 0; k < dims[2]; ++k)
  {
    // Rasterised through the CT's geometry: a contour in the wrong place would miss the mask.
    const auto raster = ratest::RasteriseSlice(contours, ct, k, sliceOfCell);
    size_t sb = 0, sa = 0, sm = 0;
    for (size_t v = 0; v < raster.size(); ++v)
    {
      const size_t idx = static_cast<size_t>(k) * raster.size() + v;
      const bool inMask = m[idx] == 1, inRaster = raster[v] != 0;
      sb += inMask && inRaster;
      sa += inRaster;
      sm += inMask;
      huSum += inRaster ? hu[idx] : 0;
    }
    both += sb;
    a += sa;
    b += sm;
    if (sm > 50)
    {
      worst = std::min(worst, ratest::Dice(sb, sa, sm));
    }
  }
  const double* d = ct->GetDirectionMatrix()->GetData();
  const double u[3] = { d[0], d[3], d[6] }, v[3] = { d[1], d[4], d[7] };
  return { ratest::Dice(both, a, b), worst, huSum / a, ratest::CountCrossings(contours, u, v) };
}
} // namespace

TEST(LabelMapToContoursData, LiverMatchesItsMaskOnTheCTGrid)
{
  const Fidelity f = Measure("totalseg-abdomen-3mm/liver.nii.gz");
  EXPECT_GE(f.Dice, 0.98);
  EXPECT_GE(f.WorstSliceDice, 0.95);
  EXPECT_GT(f.MeanHU, 20.0) << "contours must enclose soft tissue in the CT, not air or fat";
  EXPECT_LT(f.MeanHU, 200.0);
  EXPECT_EQ(f.Crossings, 0);
  std::cout << "liver: Dice " << f.Dice << ", worst slice " << f.WorstSliceDice << ", mean HU "
            << f.MeanHU << "\n";
}

TEST(LabelMapToContoursData, GallbladderMatchesItsMask)
{
  const Fidelity f = Measure("totalseg-abdomen-3mm/gallbladder.nii.gz");
  EXPECT_GE(f.Dice, 0.95);
  EXPECT_EQ(f.Crossings, 0);
  EXPECT_GT(f.MeanHU, -20.0);
  EXPECT_LT(f.MeanHU, 80.0);
  std::cout << "gallbladder: Dice " << f.Dice << ", mean HU " << f.MeanHU << "\n";
}

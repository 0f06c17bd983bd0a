// vtkRAAbdominalPhantomSource: deterministic, anatomically arranged, with the HU values, partial
// volume and topology (holes, separate vertebrae) the rest of the pipeline is tested against.
#include "RATestSupport.h"

#include "vtkRAAbdominalPhantomSource.h"
#include "vtkRALabelMapToContours.h"

#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkPointData.h"

#include <map>
#include <set>

namespace
{
using Phantom = vtkRAAbdominalPhantomSource;

struct Volumes
{
  vtkSmartPointer<vtkImageData> CT, Labels;
};

Volumes Make(unsigned seed, int size = 128, int slices = 40, double pixel = 3.0, double gap = 4.5)
{
  vtkNew<Phantom> phantom;
  phantom->SetDimensions(size, size);
  phantom->SetNumberOfSlices(slices);
  phantom->SetPixelSpacing(pixel);
  phantom->SetSliceSpacing(gap);
  phantom->SetSeed(seed);
  phantom->Update();
  return { vtkImageData::SafeDownCast(phantom->GetOutputDataObject(0)),
    vtkImageData::SafeDownCast(phantom->GetOutputDataObject(1)) };
}

struct Organ
{
  double Volume = 0; // mL
  double Centroid[3] = { 0, 0, 0 };
  double MeanHU = 0;
  size_t Voxels = 0;
};

std::map<int, Organ> Measure(const Volumes& v)
{
  std::map<int, Organ> organs;
  int dims[3];
  v.Labels->GetDimensions(dims);
  const double* s = v.Labels->GetSpacing();
  auto* lab = static_cast<unsigned char*>(v.Labels->GetScalarPointer());
  auto* hu = static_cast<short*>(v.CT->GetScalarPointer());
  for (int k = 0; k < dims[2]; ++k)
    for (int j = 0; j < dims[1]; ++j)
      for (int i = 0; i < dims[0]; ++i)
      {
        const size_t n = (static_cast<size_t>(k) * dims[1] + j) * dims[0] + i;
        Organ& o = organs[lab[n]];
        double p[3];
        v.Labels->TransformIndexToPhysicalPoint(i, j, k, p);
        for (int a = 0; a < 3; ++a)
          o.Centroid[a] += p[a];
        o.MeanHU += hu[n];
        ++o.Voxels;
      }
  for (auto& kv : organs)
  {
    for (double& c : kv.second.Centroid)
      c /= kv.second.Voxels;
    kv.second.MeanHU /= kv.second.Voxels;
    kv.second.Volume = kv.second.Voxels * s[0] * s[1] * s[2] / 1000.0;
  }
  return organs;
}
} // namespace

TEST(AbdominalPhantom, SameSeedSameVolume)
{
  const Volumes a = Make(7), b = Make(7), c = Make(8);
  const vtkIdType n = a.CT->GetNumberOfPoints();
  auto* pa = static_cast<short*>(a.CT->GetScalarPointer());
  auto* pb = static_cast<short*>(b.CT->GetScalarPointer());
  auto* pc = static_cast<short*>(c.CT->GetScalarPointer());
  EXPECT_TRUE(std::equal(pa, pa + n, pb));
  EXPECT_FALSE(std::equal(pa, pa + n, pc));
  auto* la = static_cast<unsigned char*>(a.Labels->GetScalarPointer());
  auto* lc = static_cast<unsigned char*>(c.Labels->GetScalarPointer());
  EXPECT_TRUE(std::equal(la, la + n, lc)) << "the seed changes noise, not anatomy";
}

TEST(AbdominalPhantom, AnatomyIsPlausible)
{
  const auto organs = Measure(Make(1));
  for (int l = 1; l < Phantom::NumberOfLabels; ++l)
  {
    ASSERT_TRUE(organs.count(l)) << Phantom::GetLabelName(l) << " missing";
  }
  const Organ& liver = organs.at(Phantom::Liver);
  const Organ& gb = organs.at(Phantom::Gallbladder);
  EXPECT_GT(liver.Volume, 1000.0);
  EXPECT_LT(liver.Volume, 2500.0);
  EXPECT_GT(gb.Volume, 20.0);
  EXPECT_LT(gb.Volume, 90.0);
  // Patient's right is -x in LPS; the gallbladder sits under (inferior to) the liver.
  EXPECT_LT(liver.Centroid[0], -20.0);
  EXPECT_LT(gb.Centroid[2], liver.Centroid[2] - 30.0);
  EXPECT_LT(organs.at(Phantom::RightKidney).Centroid[0], 0.0);
  EXPECT_GT(organs.at(Phantom::LeftKidney).Centroid[0], 0.0);
  EXPECT_GT(organs.at(Phantom::Spine).Centroid[1], 50.0) << "posterior";
  EXPECT_NEAR(liver.MeanHU, 108.0, 15.0);
  EXPECT_NEAR(gb.MeanHU, 12.0, 12.0);
  EXPECT_LT(organs.at(Phantom::Lungs).MeanHU, -700.0);
  EXPECT_GT(organs.at(Phantom::Spine).MeanHU, 300.0);
}

TEST(AbdominalPhantom, SpineHasHolesAndSeparateVertebrae)
{
  const Volumes v = Make(1, 160, 50, 2.0, 3.0);
  vtkNew<vtkRALabelMapToContours> contours;
  contours->SetInputData(v.Labels);
  contours->SetLabel(Phantom::Spine);
  contours->Update();
  vtkPolyData* out = contours->GetOutput();
  const double n[3] = { 0, 0, 1 };
  std::set<int> slicesWithHole, slices;
  const auto loops = ratest::Loops(out);
  for (size_t c = 0; c < loops.size(); ++c)
  {
    double area = 0;
    for (size_t i = 0; i < loops[c].size(); ++i)
    {
      const auto& p = loops[c][i];
      const auto& q = loops[c][(i + 1) % loops[c].size()];
      area += 0.5 * (p[0] * q[1] - q[0] * p[1]) * n[2];
    }
    const int k = static_cast<int>(out->GetCellData()->GetArray("SliceIndex")->GetComponent(c, 0));
    slices.insert(k);
    if (area < 0)
      slicesWithHole.insert(k);
  }
  EXPECT_GT(slicesWithHole.size(), 10u) << "the spinal canal is a hole in the bone";
  EXPECT_LT(slices.size(), 50u) << "discs separate the vertebrae: some slices have no bone";
}

TEST(AbdominalPhantom, PartialVolumeOnBoundaries)
{
  // Without noise, voxels on the liver boundary take values between fat and liver.
  vtkNew<Phantom> phantom;
  phantom->SetDimensions(96, 96);
  phantom->SetNumberOfSlices(20);
  phantom->SetPixelSpacing(4.0);
  phantom->SetSliceSpacing(6.0);
  phantom->SetNoiseStandardDeviation(0.0);
  phantom->Update();
  auto* hu = static_cast<short*>(
    vtkImageData::SafeDownCast(phantom->GetOutputDataObject(0))->GetScalarPointer());
  std::set<short> values(hu, hu + 96 * 96 * 20);
  size_t between = 0;
  for (short s : values)
    between += s > -60 && s < 100;
  EXPECT_GT(between, 50u);
}

// vtkRAPlanarContoursToSurface on every organ of the real data: TotalSegmentator liver
// and gallbladder, the frog's liver, stomach, kidney and lung, and every ROI with contours of both
// RT Structure Sets. Each surface must be watertight, manifold, oriented and free of
// self-intersections; the TotalSegmentator ones must also match their label map.
#include "RAContourChecks.h"
#include "RASurfaceChecks.h"
#include "RASurfaceFidelity.h"
#include "RATestImages.h"

#include "vtkRALabelMapToContours.h"
#include "vtkRARTStructReader.h"

namespace
{
using ratest::LabelContours;
using ratest::ReadImage;

vtkSmartPointer<vtkPolyData> RTContours(const std::string& file, const std::string& roi)
{
  vtkNew<vtkRARTStructReader> reader;
  reader->SetFileName(ratest::Data(file).c_str());
  reader->SetROIName(roi.c_str());
  reader->Update();
  return reader->GetOutput();
}
} // namespace

TEST(PlanarContoursToSurfaceData, TotalSegmentatorLiverAndGallbladder)
{
  struct Case
  {
    const char* File;
    double MinDice;
  };
  for (const Case& c : { Case{ "totalseg-abdomen-3mm/liver.nii.gz", 0.98 },
         Case{ "totalseg-abdomen-3mm/gallbladder.nii.gz", 0.95 } })
  {
    vtkSmartPointer<vtkImageData> labels = ReadImage(c.File);
    auto r = ratest::Reconstruct(LabelContours(labels, 1));
    ASSERT_TRUE(r.Errors.empty()) << c.File << ": " << r.Errors[0];
    ratest::ExpectValidClosedSurface(r.Surface, c.File);
    const ratest::Fidelity f = ratest::Compare(r.Surface, labels, 1);
    EXPECT_GE(f.Dice, c.MinDice) << c.File;
    EXPECT_LE(f.MeanDistance, 0.6) << c.File << ": mean symmetric surface distance, mm";
    std::cout << c.File << ": Dice " << f.Dice << ", mean surface distance " << f.MeanDistance
              << " mm, " << r.Surface->GetNumberOfPolys() << " faces\n";
  }
}

TEST(PlanarContoursToSurfaceData, FrogOrgans)
{
  vtkSmartPointer<vtkImageData> frog = ReadImage("frog-tissue/frogtissue.mhd");
  // 8 kidney, 10 liver, 11 lung, 15 stomach (VTK's frog tissue codes).
  for (int label : { 8, 10, 11, 15 })
  {
    auto r = ratest::Reconstruct(LabelContours(frog, label));
    ASSERT_TRUE(r.Errors.empty()) << "frog label " << label << ": " << r.Errors[0];
    ratest::ExpectValidClosedSurface(r.Surface, "frog label " + std::to_string(label));
  }
}

TEST(PlanarContoursToSurfaceData, EveryRTStructROI)
{
  const std::vector<std::pair<const char*, std::vector<const char*>>> sets = {
    { "rtstruct-pancreas-ct-cb-001/rtstruct.dcm",
      { "Bowel_sm_planCT", "Stomach_duo_planCT", "LUNG_L", "LUNG_R", "ROI" } },
    { "dicompyler-breast-rtss/rtss.dcm",
      { "BODY",
        "Lt Lung",
        "Heart",
        "Breast",
        "Nodes",
        "Scar",
        "Borders",
        "Tumor Bed",
        "Tumor Bed Block" } }
  };
  for (const auto& set : sets)
  {
    for (const char* roi : set.second)
    {
      auto r = ratest::Reconstruct(RTContours(set.first, roi));
      ASSERT_TRUE(r.Errors.empty()) << roi << ": " << r.Errors[0];
      ratest::ExpectValidClosedSurface(r.Surface, roi);
    }
  }
}

TEST(PlanarContoursToSurfaceData, SameInputSameMeshVertexForVertex)
{
  // CGAL iterates some of its containers in address order; the output must not follow it.
  vtkSmartPointer<vtkImageData> labels = ReadImage("totalseg-abdomen-3mm/liver.nii.gz");
  vtkSmartPointer<vtkPolyData> contours = LabelContours(labels, 1);
  auto first = ratest::Reconstruct(contours);
  std::vector<char> noise(1 << 20, 1); // shift later allocations
  auto second = ratest::Reconstruct(contours);
  ratest::ExpectSameMesh(first.Surface, second.Surface);
}

// vtkRAPlanarContoursToSurface on every organ of the real data (issue 3): TotalSegmentator liver
// and gallbladder, the frog's liver, stomach, kidney and lung, and every ROI with contours of both
// RT Structure Sets. Each surface must be watertight, manifold, oriented and free of
// self-intersections; the TotalSegmentator ones must also match their label map.
#include "RAContourChecks.h"
#include "RASurfaceChecks.h"
#include "RATestImages.h"

#include "vtkRALabelMapToContours.h"
#include "vtkRARTStructReader.h"

#include "vtkDiscreteFlyingEdges3D.h"
#include "vtkImageStencilToImage.h"
#include "vtkMatrix3x3.h"
#include "vtkPointData.h"
#include "vtkPolyDataToImageStencil.h"
#include "vtkTransform.h"
#include "vtkTransformPolyDataFilter.h"

namespace
{
using ratest::ReadImage;

vtkSmartPointer<vtkPolyData> LabelContours(vtkImageData* labels, int label)
{
  vtkNew<vtkRALabelMapToContours> contours;
  contours->SetInputData(labels);
  contours->SetLabel(label);
  contours->Update();
  return contours->GetOutput();
}

vtkSmartPointer<vtkPolyData> RTContours(const std::string& file, const std::string& roi)
{
  vtkNew<vtkRARTStructReader> reader;
  reader->SetFileName(ratest::Data(file).c_str());
  reader->SetROIName(roi.c_str());
  reader->Update();
  return reader->GetOutput();
}

/// The surface in the image's axis-aligned frame (index * spacing + origin), where VTK's
/// stencil and contour filters work.
vtkSmartPointer<vtkPolyData> ToImageFrame(vtkPolyData* surface, vtkImageData* image)
{
  vtkNew<vtkTransform> t;
  const double* o = image->GetOrigin();
  double m[16] = { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1 };
  const double* d = image->GetDirectionMatrix()->GetData();
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      m[4 * r + c] = d[3 * c + r]; // transpose: physical -> index axes
    }
  }
  t->Translate(o);
  t->Concatenate(m);
  t->Translate(-o[0], -o[1], -o[2]);
  vtkNew<vtkTransformPolyDataFilter> f;
  f->SetInputData(surface);
  f->SetTransform(t);
  f->Update();
  return f->GetOutput();
}

struct Fidelity
{
  double Dice, MeanDistance;
};

/// Dice of the voxelised surface against the label, and mean symmetric distance (mm) to the
/// label's voxel-boundary surface (discrete flying edges, no smoothing).
Fidelity Compare(vtkPolyData* surface, vtkImageData* labels, int label)
{
  vtkSmartPointer<vtkPolyData> local = ToImageFrame(surface, labels);
  vtkNew<vtkPolyDataToImageStencil> stencil;
  stencil->SetInputData(local);
  stencil->SetOutputOrigin(labels->GetOrigin());
  stencil->SetOutputSpacing(labels->GetSpacing());
  stencil->SetOutputWholeExtent(labels->GetExtent());
  vtkNew<vtkImageStencilToImage> mask;
  mask->SetInputConnection(stencil->GetOutputPort());
  mask->SetInsideValue(1);
  mask->SetOutsideValue(0);
  mask->SetOutputScalarTypeToUnsignedChar();
  mask->Update();
  auto* ours = static_cast<unsigned char*>(mask->GetOutput()->GetScalarPointer());
  vtkDataArray* ref = labels->GetPointData()->GetScalars();
  size_t both = 0, a = 0, b = 0;
  for (vtkIdType v = 0; v < ref->GetNumberOfTuples(); ++v)
  {
    const bool inRef = ref->GetComponent(v, 0) == label, inOurs = ours[v] != 0;
    both += inRef && inOurs;
    a += inOurs;
    b += inRef;
  }
  // Reference: the label's voxel surface. Flying edges maps through the direction matrix, so it
  // is in patient space like the reconstruction.
  vtkNew<vtkDiscreteFlyingEdges3D> iso;
  iso->SetInputData(labels);
  iso->SetValue(0, label);
  vtkNew<vtkRAMeshQuality> quality;
  quality->SetInputData(surface);
  quality->SetInputConnection(1, iso->GetOutputPort());
  quality->ComputeSelfIntersectionsOff();
  quality->Update();
  const double d = quality->GetMeanDistance();
  return { ratest::Dice(both, a, b), d };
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
    const Fidelity f = Compare(r.Surface, labels, 1);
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

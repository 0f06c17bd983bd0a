// Mesh processing on the TotalSegmentator reconstructions: the simplification keeps the
// surface closed, manifold, free of self-intersections and of the same genus at 10% of the
// faces, with a Hausdorff error no larger than vtkQuadricDecimation's at the same face count;
// the remeshed models stay faithful to the reconstruction and to the label map.
#include "RAMeshFixtures.h"
#include "RASurfaceChecks.h"
#include "RASurfaceFidelity.h"
#include "RATestImages.h"

#include "vtkRAAdvancingFrontRemeshing.h"
#include "vtkRAQuadricSimplification.h"

#include "vtkPoints.h"
#include "vtkQuadricDecimation.h"

namespace
{
struct Organ
{
  vtkSmartPointer<vtkImageData> Labels;
  vtkSmartPointer<vtkPolyData> Surface;
};

Organ Reconstructed(const std::string& file, double spacing = 0.0)
{
  Organ o;
  o.Labels = ratest::ReadImage(file);
  auto r = ratest::Reconstruct(ratest::LabelContours(o.Labels, 1), spacing);
  EXPECT_TRUE(r.Errors.empty()) << file;
  o.Surface = r.Surface;
  return o;
}

vtkSmartPointer<vtkPolyData> Simplified(vtkPolyData* surface, double keep)
{
  vtkNew<vtkRAQuadricSimplification> s;
  s->SetInputData(surface);
  s->SetTargetReduction(1.0 - keep);
  s->Update();
  return s->GetOutput();
}
}

TEST(MeshProcessingData, SimplificationToTenPercentStaysValid)
{
  for (const char* file :
    { "totalseg-abdomen-3mm/liver.nii.gz", "totalseg-abdomen-3mm/gallbladder.nii.gz" })
  {
    const Organ organ = Reconstructed(file);
    const auto before = ratest::Measure(organ.Surface);
    vtkSmartPointer<vtkPolyData> ours = Simplified(organ.Surface, 0.1);
    const auto q = ratest::Measure(ours, organ.Surface);
    EXPECT_LE(q.Faces, before.Faces / 10 + 1) << file;
    ratest::ExpectClosedManifold(q, before.Genus, file);
    std::cout << file << ": " << before.Faces << " -> " << q.Faces << " faces, Hausdorff "
              << q.Hausdorff << " mm\n";
  }
}

TEST(MeshProcessingData, SimplificationBeatsVtkQuadricDecimationOnAFineLiver)
{
  // P_spacing 0.5 mm: a ~180k-face liver, the size the figures are about.
  const Organ organ = Reconstructed("totalseg-abdomen-3mm/liver.nii.gz", 0.5);
  vtkSmartPointer<vtkPolyData> ours = Simplified(organ.Surface, 0.1);
  vtkNew<vtkQuadricDecimation> peer;
  peer->SetInputData(organ.Surface);
  peer->SetTargetReduction(
    1.0 - static_cast<double>(ours->GetNumberOfPolys()) / organ.Surface->GetNumberOfPolys());
  peer->Update();
  const auto q = ratest::Measure(ours, organ.Surface);
  const auto p = ratest::Measure(peer->GetOutput(), organ.Surface);
  ratest::ExpectClosedManifold(q, ratest::Measure(organ.Surface).Genus, "fine liver");
  EXPECT_NEAR(static_cast<double>(p.Faces), static_cast<double>(q.Faces), 0.01 * q.Faces);
  EXPECT_LT(q.Hausdorff, p.Hausdorff);
  std::cout << "fine liver at " << q.Faces << " faces: Hausdorff ours " << q.Hausdorff
            << " mm, vtkQuadricDecimation " << p.Hausdorff << " mm\n";
}

TEST(MeshProcessingData, RemeshedModelsStayFaithful)
{
  struct Case
  {
    const char* File;
    double MinDice;
    bool Graded; ///< edges graded by curvature
  };
  for (const Case& c : { Case{ "totalseg-abdomen-3mm/liver.nii.gz", 0.97, false },
         Case{ "totalseg-abdomen-3mm/liver.nii.gz", 0.97, true },
         Case{ "totalseg-abdomen-3mm/gallbladder.nii.gz", 0.93, false },
         Case{ "totalseg-abdomen-3mm/gallbladder.nii.gz", 0.93, true } })
  {
    const Organ organ = Reconstructed(c.File);
    vtkNew<vtkRAAdvancingFrontRemeshing> remesh;
    remesh->SetGradeByCurvature(c.Graded);
    remesh->SetInputData(organ.Surface);
    remesh->SetTargetNumberOfFaces(organ.Surface->GetNumberOfPolys());
    remesh->Update();
    vtkPolyData* model = remesh->GetOutput();
    const auto before = ratest::Measure(organ.Surface);
    const auto q = ratest::Measure(model, organ.Surface);
    ratest::ExpectClosedManifold(q, before.Genus, c.File);
    EXPECT_NEAR(q.Volume, before.Volume, 0.01 * before.Volume) << c.File;
    EXPECT_LE(q.Mean, 0.3) << c.File << ": mean distance to the reconstruction, mm";
    const ratest::Fidelity f = ratest::Compare(model, organ.Labels, 1);
    EXPECT_GE(f.Dice, c.MinDice) << c.File;
    EXPECT_GE(q.MinAngle, 30.0) << c.File;
    EXPECT_LE(q.MaxAngle, 120.0) << c.File;
    EXPECT_EQ(remesh->GetRemainingBadTriangles(), 0) << c.File;
    // Half a 3 mm slice (the bound for livers).
    EXPECT_LE(q.Hausdorff, 1.5) << c.File;
    std::cout << c.File << (c.Graded ? ", graded" : "") << ": " << q.Faces << " faces, angles ["
              << q.MinAngle << ", " << q.MaxAngle << "], mean " << q.Mean << " mm, Hausdorff "
              << q.Hausdorff << " mm, Dice " << f.Dice << ", volume "
              << 100 * (q.Volume / before.Volume - 1) << "%\n";
  }
}

/// A remesh of a liver as a model must be: closed, manifold, of the input's genus, every angle in
/// [30, 120] degrees, and within 0.3 mm on average and half a 3 mm slice at most of the input.
ratest::QualitySummary ExpectLiverRemeshWithinBounds(vtkRAAdvancingFrontRemeshing* remesh,
  vtkPolyData* input,
  const std::string& what)
{
  const auto q = ratest::Measure(remesh->GetOutput(), input);
  ratest::ExpectClosedManifold(q, ratest::Measure(input).Genus, what);
  EXPECT_EQ(remesh->GetRemainingBadTriangles(), 0) << what;
  EXPECT_GE(q.MinAngle, 30.0) << what;
  EXPECT_LE(q.MaxAngle, 120.0) << what;
  EXPECT_LE(q.Mean, 0.3) << what;
  EXPECT_LE(q.Hausdorff, 1.5) << what;
  std::cout << what << ": " << q.Faces << " faces, angles [" << q.MinAngle << ", " << q.MaxAngle
            << "], mean " << q.Mean << " mm, Hausdorff " << q.Hausdorff << " mm\n";
  return q;
}

TEST(MeshProcessingData, FineLiverFromFloatPointsReachesItsConeTip)
{
  // The benchmark's liver with its points rounded to floats, as a .vtp file keeps them: the
  // uniform remesh then ends elsewhere and left a cone tip (about 1.3 mm across, 1.5 mm tall)
  // 1.51 mm off, more than 0.6 of its 2.245 mm edges (1.59 mm read back from a file by
  // `rapid-anatomy remesh`). The part is remeshed again with shorter edges around the tip, and
  // that mesh is kept: clean, and within half a 3 mm slice.
  const Organ organ = Reconstructed("totalseg-abdomen-3mm/liver.nii.gz", 0.5);
  vtkNew<vtkPolyData> rounded;
  rounded->DeepCopy(organ.Surface);
  vtkNew<vtkPoints> floats;
  floats->SetDataTypeToFloat();
  floats->DeepCopy(organ.Surface->GetPoints());
  rounded->SetPoints(floats);
  vtkNew<vtkRAAdvancingFrontRemeshing> remesh;
  remesh->SetInputData(rounded);
  remesh->SetTargetEdgeLength(2.245);
  remesh->Update();
  ExpectLiverRemeshWithinBounds(remesh, rounded, "fine liver, float points");
  EXPECT_EQ(remesh->GetTipRefinedParts(), 1);
}

TEST(MeshProcessingData, FineLiverRemeshedToFortyThousandFacesKeepsTheAngleBounds)
{
  // The benchmark's case (ra-benchmark-mesh-processing): the ~180k-face liver remeshed to about
  // 40k faces. Its last triangles outside the bounds sit on slice-cap rims, where the repairs
  // stall until their neighbourhoods are shaken. Half a 3 mm slice, as for the other livers: the
  // spike the reconstruction leaves where a lobe meets the body, thinner than an edge, is reached
  // by the split-pull stage's retries with the other edges of the nearest triangle (1.63 mm off
  // before them, 1.37 mm with them).
  const Organ organ = Reconstructed("totalseg-abdomen-3mm/liver.nii.gz", 0.5);
  vtkNew<vtkRAAdvancingFrontRemeshing> remesh;
  remesh->SetInputData(organ.Surface);
  remesh->SetTargetNumberOfFaces(40000);
  remesh->Update();
  ExpectLiverRemeshWithinBounds(remesh, organ.Surface, "fine liver remeshed");
}

TEST(MeshProcessingData, FineLiverWithGradedEdgesStaysWithinHalfASlice)
{
  // The same with edges graded by curvature: the fin the reconstruction leaves where a lobe
  // meets the body is gone round, at about the same face count (by a second graded try, refined
  // around the input vertices the first left off the mesh, where the first does not).
  const Organ organ = Reconstructed("totalseg-abdomen-3mm/liver.nii.gz", 0.5);
  vtkNew<vtkRAAdvancingFrontRemeshing> remesh;
  remesh->SetInputData(organ.Surface);
  remesh->SetTargetNumberOfFaces(40000);
  remesh->GradeByCurvatureOn();
  remesh->Update();
  const auto q =
    ExpectLiverRemeshWithinBounds(remesh, organ.Surface, "fine liver remeshed, graded");
  EXPECT_EQ(remesh->GetUniformParts(), 0);
  EXPECT_EQ(remesh->GetFinerParts(), 0); // the fronts keep the liver's genus at this length
  EXPECT_LT(q.Faces, 50000);
}

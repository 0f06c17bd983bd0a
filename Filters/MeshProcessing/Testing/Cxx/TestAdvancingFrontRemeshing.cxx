// vtkRAAdvancingFrontRemeshing on surfaces with known answers: every angle within
// [30, 120] degrees, closed and manifold without self-intersections, genus and volume kept, the
// front completing without the fallback; and its bad inputs.
#include "RAMeshFixtures.h"

#include "vtkRAAdvancingFrontRemeshing.h"

#include "vtkAppendPolyData.h"
#include "vtkPlaneSource.h"
#include "vtkSMPTools.h"
#include "vtkTransform.h"
#include "vtkTransformPolyDataFilter.h"

namespace
{
struct Remeshed
{
  vtkSmartPointer<vtkPolyData> Output;
  std::vector<std::string> Errors, Warnings;
  bool FrontCompleted = false;
};

Remeshed Remesh(vtkPolyData* input, double edgeLength)
{
  vtkNew<vtkRAAdvancingFrontRemeshing> r;
  vtkNew<ratest::MessageLog> log;
  log->Watch(r);
  r->SetInputData(input);
  r->SetTargetEdgeLength(edgeLength);
  r->Update();
  return { r->GetOutput(), log->Errors, log->Warnings, r->GetAdvancingFrontCompleted() };
}

void ExpectVRReady(vtkPolyData* input, double edgeLength, int genus, const std::string& what)
{
  Remeshed r = Remesh(input, edgeLength);
  ASSERT_TRUE(r.Errors.empty()) << what << ": " << r.Errors[0];
  EXPECT_TRUE(r.FrontCompleted) << what << ": the advancing front fell back";
  const auto q = ratest::Measure(r.Output, input);
  const auto before = ratest::Measure(input);
  ratest::ExpectClosedManifold(q, genus, what);
  EXPECT_GE(q.MinAngle, 30.0) << what;
  EXPECT_LE(q.MaxAngle, 120.0) << what;
  EXPECT_NEAR(q.Volume, before.Volume, 0.01 * before.Volume) << what;
  EXPECT_LT(q.Hausdorff, 0.1 * edgeLength) << what;
  std::cout << what << ": " << q.Faces << " faces, angles [" << q.MinAngle << ", " << q.MaxAngle
            << "], Hausdorff " << q.Hausdorff << " mm\n";
}
}

TEST(AdvancingFrontRemeshing, SphereAtSeveralSizes)
{
  auto sphere = ratest::Sphere(10.0, 40);
  for (double h : { 2.0, 1.0, 0.5 })
  {
    ExpectVRReady(sphere, h, 0, "sphere, h = " + std::to_string(h));
  }
}

TEST(AdvancingFrontRemeshing, TorusKeepsItsGenus)
{
  ExpectVRReady(ratest::Torus(10.0, 3.0, 60), 0.8, 1, "torus");
}

TEST(AdvancingFrontRemeshing, RunsAgreeWhileSeedsGrowTogether)
{
  // Fronts from two seeds grow at once over one shared virtual geometry: a race in its lazily
  // built patches would show as two runs that disagree. The same input must give the same mesh.
  auto torus = ratest::Torus(10.0, 3.0, 60);
  const Remeshed a = Remesh(torus, 0.8), b = Remesh(torus, 0.8);
  ratest::ExpectSameMesh(a.Output, b.Output);
}

TEST(AdvancingFrontRemeshing, OneThreadGivesTheMeshTwoGive)
{
  // Two seeds' fronts grow on two threads, the virtual geometry's normals are computed on all of
  // them, and the smoothing and the volume match sweep the vertices block by block (32 blocks on
  // this torus): the mesh must not depend on how many threads there are.
  auto torus = ratest::Torus(10.0, 3.0, 60);
  Remeshed one;
  vtkSMPTools::LocalScope(vtkSMPTools::Config{ 1 }, [&]() { one = Remesh(torus, 0.8); });
  const Remeshed two = Remesh(torus, 0.8);
  ASSERT_GT(one.Output->GetNumberOfPolys(), 0);
  ratest::ExpectSameMesh(one.Output, two.Output);
}

// A needle 24 mm long and 3 mm across, remeshed at 2.5 mm edges: uniform edges cut across it
// (a cross-section of two or three edges), edges graded by curvature go round it. Both stay
// within the angle bounds and reach the tips (within half an edge: the uniform mesh by splits
// where no corner reaches them, 1.81 mm off without). The flat triangles' chords lose much of the
// needle's volume, the uniform mesh's most; the final offset gives both their volume back.
TEST(AdvancingFrontRemeshing, GradedEdgesGoRoundANeedle)
{
  vtkNew<vtkTransform> scale;
  scale->Scale(12, 1.5, 1.5);
  vtkNew<vtkTransformPolyDataFilter> needle;
  needle->SetInputData(ratest::Sphere(1.0, 96));
  needle->SetTransform(scale);
  needle->Update();
  vtkPolyData* input = needle->GetOutput();
  const auto before = ratest::Measure(input);
  ratest::QualitySummary q[2];
  for (int graded : { 0, 1 })
  {
    vtkNew<vtkRAAdvancingFrontRemeshing> r;
    vtkNew<ratest::MessageLog> log;
    log->Watch(r);
    r->SetInputData(input);
    r->SetTargetEdgeLength(2.5);
    r->SetGradeByCurvature(graded != 0);
    r->Update();
    ASSERT_TRUE(log->Errors.empty()) << log->Errors[0];
    EXPECT_TRUE(r->GetAdvancingFrontCompleted());
    EXPECT_EQ(r->GetUniformParts(), 0); // the graded mesh was kept
    q[graded] = ratest::Measure(r->GetOutput(), input);
    const std::string what = graded ? "graded" : "uniform";
    ratest::ExpectClosedManifold(q[graded], 0, what);
    EXPECT_GE(q[graded].MinAngle, 30.0) << what;
    EXPECT_LE(q[graded].MaxAngle, 120.0) << what;
    std::cout << "needle, " << what << ": " << q[graded].Faces << " faces, angles ["
              << q[graded].MinAngle << ", " << q[graded].MaxAngle << "], Hausdorff "
              << q[graded].Hausdorff << " mm, volume " << q[graded].Volume << " of "
              << before.Volume << " mm3\n";
  }
  EXPECT_LE(q[0].Hausdorff, 1.25);
  EXPECT_LE(q[1].Hausdorff, 1.25);
  EXPECT_GT(q[1].Faces, 2 * q[0].Faces); // the graded edges go round the needle
  for (const auto& m : q)
  {
    EXPECT_LT(std::abs(m.Volume - before.Volume), 0.01 * before.Volume);
  }
}

TEST(AdvancingFrontRemeshing, PartSmallerThanAnEdgeKeepsItsShape)
{
  // A sphere and, beside it, a flattened droplet of 1.5 mm^2 (a one-slice wafer of a label map),
  // less than one triangle of the asked 2 mm edges.
  auto droplet = ratest::Sphere(0.4, 10);
  vtkNew<vtkTransform> squash;
  squash->Translate(14, 0, 0);
  squash->Scale(1.0, 1.0, 0.5);
  vtkNew<vtkTransformPolyDataFilter> moved;
  moved->SetInputData(droplet);
  moved->SetTransform(squash);
  vtkNew<vtkAppendPolyData> both;
  both->AddInputData(ratest::Sphere(10.0, 40));
  both->AddInputConnection(moved->GetOutputPort());
  both->Update();
  Remeshed r = Remesh(both->GetOutput(), 2.0);
  ASSERT_TRUE(r.Errors.empty()) << r.Errors[0];
  const auto q = ratest::Measure(r.Output, both->GetOutput());
  ratest::ExpectClosedManifold(q, 0, "sphere and droplet");
  EXPECT_GE(q.MinAngle, 30.0);
  EXPECT_LE(q.MaxAngle, 120.0);
  EXPECT_LT(q.Hausdorff, 0.2) << "the droplet is there, in its shape";
  std::cout << "sphere and droplet: " << q.Faces << " faces, angles [" << q.MinAngle << ", "
            << q.MaxAngle << "], Hausdorff " << q.Hausdorff << " mm\n";
}

TEST(AdvancingFrontRemeshing, PartsOffsetTowardEachOtherKeepTheirVolume)
{
  // Two spheres 0.1 mm apart and a droplet less than a triangle across (so that the parts are
  // remeshed one by one), at 4 mm: the chords cut some of the volume off and each sphere's
  // MatchVolume offset gives it back, but where the spheres face each other the offsets bring
  // them within a twentieth of an edge (0.2 mm). Only the offsets round there are undone: the
  // volume came out 6.5% short when both spheres went back whole.
  auto place = [](vtkPolyData* mesh, double x, double squash)
  {
    vtkNew<vtkTransform> transform;
    transform->Translate(x, 0, 0);
    transform->Scale(1.0, 1.0, squash);
    vtkNew<vtkTransformPolyDataFilter> moved;
    moved->SetInputData(mesh);
    moved->SetTransform(transform);
    moved->Update();
    return vtkSmartPointer<vtkPolyData>(moved->GetOutput());
  };
  vtkNew<vtkAppendPolyData> parts;
  parts->AddInputData(ratest::Sphere(10.0, 60));
  parts->AddInputData(place(ratest::Sphere(10.0, 60), 20.1, 1.0));
  parts->AddInputData(place(ratest::Sphere(0.4, 10), -14.0, 0.5));
  parts->Update();
  Remeshed r = Remesh(parts->GetOutput(), 4.0);
  ASSERT_TRUE(r.Errors.empty()) << r.Errors[0];
  const auto q = ratest::Measure(r.Output, parts->GetOutput());
  const auto before = ratest::Measure(parts->GetOutput());
  ratest::ExpectClosedManifold(q, 0, "two spheres and a droplet");
  EXPECT_GE(q.MinAngle, 30.0);
  EXPECT_LE(q.MaxAngle, 120.0);
  EXPECT_NEAR(q.Volume, before.Volume, 0.01 * before.Volume) << "the offsets stay elsewhere";
  std::cout << "two spheres 0.1 mm apart: " << q.Faces << " faces, volume "
            << 100 * (q.Volume / before.Volume - 1) << "%\n";
}

TEST(AdvancingFrontRemeshing, PartWithoutAreaEnds)
{
  // A sphere and a closed part flattened onto a line (four collinear corners), which once hung
  // the remeshing in the improvement's searches for triangles near the input vertices: the part
  // is left out, and said.
  vtkNew<vtkAppendPolyData> both;
  both->AddInputData(ratest::Sphere(10.0, 40));
  vtkNew<vtkPoints> points;
  for (double x : { 14.0, 15.0, 16.0, 17.0 })
  {
    points->InsertNextPoint(x, 0, 0);
  }
  vtkNew<vtkCellArray> faces;
  for (const auto& f :
    std::vector<std::array<vtkIdType, 3>>{ { 0, 2, 1 }, { 0, 1, 3 }, { 1, 2, 3 }, { 0, 3, 2 } })
  {
    faces->InsertNextCell(3, f.data());
  }
  vtkNew<vtkPolyData> flat;
  flat->SetPoints(points);
  flat->SetPolys(faces);
  both->AddInputData(flat);
  both->Update();
  Remeshed r = Remesh(both->GetOutput(), 2.0);
  ASSERT_TRUE(r.Errors.empty()) << r.Errors[0];
  ASSERT_FALSE(r.Warnings.empty());
  EXPECT_NE(r.Warnings[0].find("Left out 1 of 2 parts"), std::string::npos) << r.Warnings[0];
  const auto q = ratest::Measure(r.Output);
  ratest::ExpectClosedManifold(q, 0, "the sphere without the flat part");
  EXPECT_GE(q.MinAngle, 30.0);
}

TEST(AdvancingFrontRemeshing, TargetFaceCountSetsTheEdgeLength)
{
  auto sphere = ratest::Sphere(10.0, 40);
  vtkNew<vtkRAAdvancingFrontRemeshing> r;
  r->SetInputData(sphere);
  r->SetTargetNumberOfFaces(5000);
  r->Update();
  const vtkIdType faces = r->GetOutput()->GetNumberOfPolys();
  EXPECT_GT(faces, 4000);
  EXPECT_LT(faces, 6000);
}

TEST(AdvancingFrontRemeshing, BadInputsAreErrors)
{
  auto expectError = [](vtkPolyData* mesh, double h, const std::string& words)
  {
    Remeshed r = Remesh(mesh, h);
    ASSERT_FALSE(r.Errors.empty()) << words;
    EXPECT_NE(r.Errors[0].find(words), std::string::npos) << r.Errors[0];
    EXPECT_EQ(r.Output->GetNumberOfPolys(), 0);
  };
  vtkNew<vtkPlaneSource> plane;
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputConnection(plane->GetOutputPort());
  triangles->Update();
  expectError(triangles->GetOutput(), 0.1, "open");
  expectError(ratest::Sphere(1.0, 20), 5.0, "too large");
  auto nan = ratest::Sphere(1, 10);
  nan->GetPoints()->SetPoint(3, std::nan(""), 0, 0);
  expectError(nan, 0.1, "NaN");
  vtkNew<vtkPolyData> empty;
  expectError(empty, 0.1, "no triangles");
}

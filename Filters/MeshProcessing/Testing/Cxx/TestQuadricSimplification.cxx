// vtkRAQuadricSimplification on meshes with known answers: targets by count, ratio and
// error; topology kept (sphere, torus); boundaries held; and every bad input of the issue.
#include "RAMeshFixtures.h"

#include "vtkRAQuadricSimplification.h"

#include "vtkPlaneSource.h"

namespace
{
struct Outcome
{
  vtkSmartPointer<vtkPolyData> Output;
  std::vector<std::string> Errors, Warnings;
};

Outcome Simplify(vtkPolyData* input, vtkIdType faces, double reduction = 0, double error = 0)
{
  vtkNew<vtkRAQuadricSimplification> s;
  vtkNew<ratest::MessageLog> log;
  log->Watch(s);
  s->SetInputData(input);
  s->SetTargetNumberOfFaces(faces);
  s->SetTargetReduction(reduction);
  s->SetMaximumError(error);
  s->Update();
  return { s->GetOutput(), log->Errors, log->Warnings };
}
}

TEST(QuadricSimplification, SphereToTenPercentStaysClosedAndRound)
{
  auto sphere = ratest::Sphere(10.0, 120); // 14,160 faces
  const vtkIdType target = sphere->GetNumberOfPolys() / 10;
  Outcome r = Simplify(sphere, target);
  ASSERT_TRUE(r.Errors.empty()) << r.Errors[0];
  const auto q = ratest::Measure(r.Output, sphere);
  EXPECT_LE(q.Faces, target);
  EXPECT_GE(q.Faces, target - 2);
  ratest::ExpectClosedManifold(q, 0, "sphere");
  EXPECT_LT(q.Hausdorff, 0.1) << "mm, on a 10 mm sphere";
  const auto before = ratest::Measure(sphere);
  EXPECT_NEAR(q.Volume, before.Volume, 0.01 * before.Volume);
}

TEST(QuadricSimplification, TorusKeepsItsHoleAndMergesSeamDuplicates)
{
  auto torus = ratest::Torus(10.0, 3.0, 120);
  Outcome r = Simplify(torus, 0, 0.95);
  ASSERT_TRUE(r.Errors.empty()) << r.Errors[0];
  ASSERT_FALSE(r.Warnings.empty()) << "the seam's repeated points must be reported as merged";
  EXPECT_NE(r.Warnings[0].find("Merged"), std::string::npos) << r.Warnings[0];
  const auto q = ratest::Measure(r.Output);
  ratest::ExpectClosedManifold(q, 1, "torus");
  EXPECT_LE(q.Faces, torus->GetNumberOfPolys() / 20 + 1);
}

TEST(QuadricSimplification, MaximumErrorBoundsTheDeviation)
{
  auto sphere = ratest::Sphere(10.0, 120);
  Outcome r = Simplify(sphere, 0, 0, 0.02);
  ASSERT_TRUE(r.Errors.empty()) << r.Errors[0];
  const auto q = ratest::Measure(r.Output, sphere);
  EXPECT_LT(q.Faces, sphere->GetNumberOfPolys() / 2) << "a sphere is smooth: most collapses fit";
  EXPECT_LT(q.Hausdorff, 0.1);
  ratest::ExpectClosedManifold(q, 0, "sphere");
}

TEST(QuadricSimplification, TriangleSoupIsWeldedFirst)
{
  auto sphere = ratest::Sphere(5.0, 40);
  Outcome r = Simplify(ratest::Soup(sphere), 200);
  ASSERT_TRUE(r.Errors.empty()) << r.Errors[0];
  ratest::ExpectClosedManifold(ratest::Measure(r.Output), 0, "welded soup");
}

TEST(QuadricSimplification, OpenMeshKeepsItsBoundary)
{
  vtkNew<vtkPlaneSource> plane;
  plane->SetResolution(30, 30);
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputConnection(plane->GetOutputPort());
  triangles->Update();
  Outcome r = Simplify(triangles->GetOutput(), 100);
  ASSERT_TRUE(r.Errors.empty()) << r.Errors[0];
  const auto q = ratest::Measure(r.Output);
  EXPECT_EQ(q.NonManifold, 0);
  EXPECT_GT(q.Boundary, 0);
  // Boundary vertices stay on the unit square's sides.
  double bounds[6];
  r.Output->GetBounds(bounds);
  EXPECT_NEAR(bounds[0], -0.5, 1e-9);
  EXPECT_NEAR(bounds[1], 0.5, 1e-9);
  EXPECT_NEAR(bounds[2], -0.5, 1e-9);
  EXPECT_NEAR(bounds[3], 0.5, 1e-9);
  EXPECT_NEAR(bounds[5] - bounds[4], 0.0, 1e-9);
}

TEST(QuadricSimplification, DegenerateTrianglesAreCollapsedAway)
{
  auto sphere = ratest::Sphere(10.0, 60);
  // Flatten one triangle: move its first corner onto the midpoint of the opposite edge.
  vtkNew<vtkIdList> ids;
  sphere->GetCellPoints(500, ids);
  double a[3], b[3];
  sphere->GetPoint(ids->GetId(1), a);
  sphere->GetPoint(ids->GetId(2), b);
  sphere->GetPoints()->SetPoint(
    ids->GetId(0), (a[0] + b[0]) / 2, (a[1] + b[1]) / 2, (a[2] + b[2]) / 2);
  Outcome r = Simplify(sphere, sphere->GetNumberOfPolys() / 4);
  ASSERT_TRUE(r.Errors.empty()) << r.Errors[0];
  vtkNew<vtkRAMeshQuality> quality;
  quality->SetInputData(r.Output);
  quality->Update();
  EXPECT_EQ(quality->GetDegenerateTriangles(), 0);
  EXPECT_EQ(quality->GetSelfIntersections(), 0);
}

TEST(QuadricSimplification, TargetsAtTheLimits)
{
  auto sphere = ratest::Sphere(10.0, 20);
  // Above the input: copied, with a warning.
  Outcome above = Simplify(sphere, 10 * sphere->GetNumberOfPolys());
  ASSERT_TRUE(above.Errors.empty());
  EXPECT_EQ(above.Output->GetNumberOfPolys(), sphere->GetNumberOfPolys());
  EXPECT_FALSE(above.Warnings.empty());
  // Four faces: a tetrahedron, still closed and valid.
  Outcome four = Simplify(sphere, 4);
  ASSERT_TRUE(four.Errors.empty());
  const auto q = ratest::Measure(four.Output);
  ratest::ExpectClosedManifold(q, 0, "down to 4 faces");
  EXPECT_LT(q.Faces, 50) << "a sphere can go down to a few faces";
  EXPECT_EQ(q.Faces > 4, !four.Warnings.empty()) << "stopping above the target is reported";
  // One to three faces: an error, no output.
  for (vtkIdType n : { 1, 3 })
  {
    Outcome bad = Simplify(sphere, n);
    ASSERT_FALSE(bad.Errors.empty()) << n;
    EXPECT_NE(bad.Errors[0].find("at least 4"), std::string::npos) << bad.Errors[0];
    EXPECT_EQ(bad.Output->GetNumberOfPolys(), 0);
  }
  // A torus cannot become a tetrahedron: it stops above, keeps genus 1, and says so.
  Outcome torus = Simplify(ratest::Torus(10, 3, 40), 4);
  ASSERT_TRUE(torus.Errors.empty());
  ratest::ExpectClosedManifold(ratest::Measure(torus.Output), 1, "torus at its limit");
  EXPECT_GT(torus.Output->GetNumberOfPolys(), 4);
}

TEST(QuadricSimplification, BadInputsAreErrors)
{
  auto expectError = [](vtkPolyData* mesh, const std::string& words)
  {
    Outcome r = Simplify(mesh, 10);
    ASSERT_FALSE(r.Errors.empty()) << words;
    EXPECT_NE(r.Errors[0].find(words), std::string::npos) << r.Errors[0];
    EXPECT_EQ(r.Output->GetNumberOfPolys(), 0);
  };
  // NaN coordinates.
  auto nan = ratest::Sphere(1, 10);
  nan->GetPoints()->SetPoint(3, std::nan(""), 0, 0);
  expectError(nan, "NaN");
  // A cell that refers to a point the mesh does not have (a damaged file): an error, not a read
  // past the points.
  auto dangling = ratest::Sphere(1, 10);
  vtkNew<vtkCellArray> cells;
  cells->DeepCopy(dangling->GetPolys());
  const vtkIdType beyond[3] = { 0, 1, dangling->GetNumberOfPoints() + 5 };
  cells->InsertNextCell(3, beyond);
  dangling->SetPolys(cells);
  expectError(dangling, "refers to point");
  // Three triangles on one edge.
  vtkNew<vtkPoints> points;
  points->InsertNextPoint(0, 0, 0);
  points->InsertNextPoint(1, 0, 0);
  points->InsertNextPoint(0, 1, 0);
  points->InsertNextPoint(0, -1, 0);
  points->InsertNextPoint(0, 0, 1);
  vtkNew<vtkCellArray> fan;
  for (vtkIdType c : { 2, 3, 4 })
  {
    const vtkIdType t[3] = { 0, 1, c };
    fan->InsertNextCell(3, t);
  }
  vtkNew<vtkPolyData> nonManifold;
  nonManifold->SetPoints(points);
  nonManifold->SetPolys(fan);
  expectError(nonManifold, "same direction");
  // Empty and non-triangle input.
  vtkNew<vtkPolyData> empty;
  expectError(empty, "no triangles");
  vtkNew<vtkPlaneSource> quads;
  quads->Update();
  expectError(quads->GetOutput(), "must be triangles");
}

// vtkRALabelMapToContours on synthetic label maps with known answers: holes, islands, orientation
// under any direction matrix, saddles, topology kept by smoothing, and the error cases.
#include "RAContourChecks.h"

#include "vtkRALabelMapToContours.h"

#include "vtkMatrix3x3.h"
#include "vtkPointData.h"

namespace
{
/// A 64 x 64 x 3 label map, 1 mm pixels, painted by \a inside(i, j, k) -> label.
template<class F>
vtkSmartPointer<vtkImageData> Paint(F inside, const double* direction = nullptr)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(64, 64, 3);
  image->SetSpacing(1.0, 1.0, 2.5);
  image->SetOrigin(-10, 20, 5);
  if (direction)
  {
    image->SetDirectionMatrix(direction);
  }
  image->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  auto* v = static_cast<unsigned char*>(image->GetScalarPointer());
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j < 64; ++j)
      for (int i = 0; i < 64; ++i)
        v[(k * 64 + j) * 64 + i] = static_cast<unsigned char>(inside(i, j, k));
  return image;
}

struct Result
{
  vtkSmartPointer<vtkPolyData> Contours;
  std::vector<std::string> Errors;
};

Result Contour(vtkImageData* image, int label, double sigma = 0.7)
{
  vtkNew<vtkRALabelMapToContours> filter;
  vtkNew<ratest::MessageLog> log;
  log->Watch(filter);
  filter->SetInputData(image);
  filter->SetLabel(label);
  filter->SetSmoothingSigma(sigma);
  filter->Update();
  return { filter->GetOutput(), log->Errors };
}

const double* Normal(vtkPolyData* contours)
{
  return static_cast<vtkDataArray*>(contours->GetFieldData()->GetArray("SliceNormal"))
    ->GetTuple3(0);
}

auto Annulus = [](int i, int j, int k)
{
  const double r2 = (i - 31.5) * (i - 31.5) + (j - 31.5) * (j - 31.5);
  return k == 1 && r2 <= 20.0 * 20.0 && r2 > 8.0 * 8.0 ? 2 : 0;
};
} // namespace

TEST(LabelMapToContours, AnnulusGivesOuterLoopAndHole)
{
  Result r = Contour(Paint(Annulus), 2);
  ASSERT_TRUE(r.Errors.empty());
  const auto loops = ratest::Loops(r.Contours);
  ASSERT_EQ(loops.size(), 2u) << "slices without the label give nothing";
  double n[3];
  std::copy(Normal(r.Contours), Normal(r.Contours) + 3, n);
  EXPECT_NEAR(n[2], 1.0, 1e-9);
  std::vector<double> areas;
  for (size_t c = 0; c < loops.size(); ++c)
  {
    EXPECT_EQ(r.Contours->GetCellData()->GetArray("SliceIndex")->GetComponent(c, 0), 1);
    EXPECT_NEAR(
      r.Contours->GetCellData()->GetArray("SlicePosition")->GetComponent(c, 0), 7.5, 1e-9);
    for (const auto& p : loops[c])
    {
      EXPECT_NEAR(p[2], 7.5, 1e-9) << "on the slice plane";
    }
    areas.push_back(ratest::SignedArea(loops[c], n));
  }
  std::sort(areas.begin(), areas.end());
  EXPECT_NEAR(areas[1], M_PI * 400.0, 0.03 * M_PI * 400.0) << "outer: counter-clockwise";
  EXPECT_NEAR(areas[0], -M_PI * 64.0, 0.08 * M_PI * 64.0) << "hole: clockwise";
  const double u[3] = { 1, 0, 0 }, v[3] = { 0, 1, 0 };
  EXPECT_EQ(ratest::CountCrossings(r.Contours, u, v), 0);
}

TEST(LabelMapToContours, OrientationFollowsTheSliceNormalUnderAnyDirection)
{
  // Mirrored and rotated grids: the outer loop is still counter-clockwise about SliceNormal.
  const double c = std::cos(0.4), s = std::sin(0.4);
  const double mirrored[9] = { -1, 0, 0, 0, 1, 0, 0, 0, 1 };
  const double oblique[9] = { c, 0, s, 0, 1, 0, -s, 0, c };
  for (const double* d : { mirrored, oblique })
  {
    Result r = Contour(Paint(Annulus, d), 2);
    ASSERT_TRUE(r.Errors.empty());
    const double* n = Normal(r.Contours);
    double outer = 0, hole = 0;
    for (const auto& loop : ratest::Loops(r.Contours))
    {
      const double a = ratest::SignedArea(loop, n);
      (std::fabs(a) > 700 ? outer : hole) = a;
      for (const auto& p : loop)
      {
        // Every point lies on the plane at the slice position along the normal.
        EXPECT_NEAR(p[0] * n[0] + p[1] * n[1] + p[2] * n[2],
          r.Contours->GetCellData()->GetArray("SlicePosition")->GetComponent(0, 0),
          1e-6);
      }
    }
    EXPECT_GT(outer, 0);
    EXPECT_LT(hole, 0);
  }
}

TEST(LabelMapToContours, SmoothingKeepsOnePixelIslandsAndGaps)
{
  // One isolated pixel, and two blocks one pixel apart: three loops at any smoothing.
  auto image = Paint(
    [](int i, int j, int k)
    {
      if (k != 0)
        return 0;
      if (i == 5 && j == 5)
        return 1;
      return (j >= 20 && j < 40 && ((i >= 10 && i < 30) || (i >= 31 && i < 50))) ? 1 : 0;
    });
  for (double sigma : { 0.0, 0.7, 1.5 })
  {
    Result r = Contour(image, 1, sigma);
    ASSERT_TRUE(r.Errors.empty());
    EXPECT_EQ(r.Contours->GetNumberOfLines(), 3) << "sigma " << sigma;
  }
}

TEST(LabelMapToContours, SaddlesNeverCross)
{
  // A checkerboard is all saddles.
  auto image = Paint([](int i, int j, int k)
    { return k == 0 && i > 10 && i < 30 && j > 10 && j < 30 && (i + j) % 2 == 0 ? 1 : 0; });
  for (double sigma : { 0.0, 0.7 })
  {
    Result r = Contour(image, 1, sigma);
    ASSERT_TRUE(r.Errors.empty());
    const double u[3] = { 1, 0, 0 }, v[3] = { 0, 1, 0 };
    EXPECT_EQ(ratest::CountCrossings(r.Contours, u, v), 0) << "sigma " << sigma;
    for (const auto& loop : ratest::Loops(r.Contours))
    {
      EXPECT_GT(ratest::SignedArea(loop, Normal(r.Contours)), 0);
    }
  }
}

TEST(LabelMapToContours, AbsentLabelAndEmptyMapAreErrors)
{
  Result absent = Contour(Paint(Annulus), 7);
  ASSERT_FALSE(absent.Errors.empty());
  EXPECT_NE(absent.Errors[0].find("Label 7 is absent"), std::string::npos);
  EXPECT_NE(absent.Errors[0].find("labels present: 2"), std::string::npos);
  Result empty = Contour(Paint([](int, int, int) { return 0; }), 1);
  ASSERT_FALSE(empty.Errors.empty());
  EXPECT_NE(empty.Errors[0].find("empty"), std::string::npos);
}
